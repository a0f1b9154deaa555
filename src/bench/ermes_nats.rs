//! `ultraport bench ermes --bus nats://HOST:PORT`: Ermes over a NATS server, next to the in-process
//! figures of the same report (`ermes_bench.rs`).
//!
//! Metrics (`nats.` prefix), two connections of this process to the server (subjects under a prefix
//! of their own, so a shared server's other traffic is not read):
//! - `nats.rtt_p50_us`, `nats.rtt_p99_us`: round trips of a small envelope (a `Tick`), request and
//!   reply, one at a time, answered by a thread on the second connection;
//! - `nats.msgs_per_s`: one-way throughput of the same envelopes, published by one connection and
//!   received, decoded and checked by the other; `nats.lost` the ones that did not arrive.

use std::time::{Duration, Instant};

use anyhow::{Context, Result, ensure};
use ermes::nats::{NatsAuth, NatsBus};
use ermes::{Address, Envelope, Message, Subsystem, Tick};

use super::Report;

const SPECUS: Address = Address::Subsystem(Subsystem::Specus);
const NUCLEUS: Address = Address::Subsystem(Subsystem::Nucleus);

fn tick(seq: u64) -> Envelope {
    Envelope {
        seq,
        from: NUCLEUS,
        to: SPECUS,
        body: Message::Tick(Tick {
            frame: seq,
            time_s: seq as f64 / 25.0,
        }),
    }
}

pub fn run(report: &mut Report, url: &str, quick: bool) -> Result<()> {
    let auth = NatsAuth::from_env();
    let prefix = format!("ermes-bench-{}", std::process::id());
    let connect =
        || NatsBus::connect(url, &auth, &prefix).with_context(|| format!("NATS at {url}"));
    let (client, server) = (connect()?, connect()?);
    let (round_trips, messages) = if quick {
        (2_000, 50_000)
    } else {
        (20_000, 1_000_000)
    };

    // Round trips: a responder thread echoes each request.
    let mut inbox = server.subscribe(SPECUS)?;
    let responder = std::thread::spawn(move || -> Result<NatsBus> {
        let mut answered = 0;
        while answered < round_trips + 100 {
            let Some(m) = server.recv(&mut inbox, Duration::from_secs(10))? else {
                anyhow::bail!("the responder heard nothing for 10 s");
            };
            if let Some(reply) = m.reply {
                server.respond(&reply, &m.envelope)?;
                answered += 1;
            }
        }
        Ok(server)
    });
    let mut rtts = Vec::with_capacity(round_trips);
    for i in 0..round_trips + 100 {
        let t = Instant::now();
        let back = client.request(&tick(i as u64), Duration::from_secs(5))?;
        if i >= 100 {
            rtts.push(t.elapsed().as_secs_f64() * 1e6);
        }
        ensure!(
            back.seq == i as u64,
            "round trip {i} came back as {}",
            back.seq
        );
    }
    let server = responder
        .join()
        .map_err(|_| anyhow::anyhow!("the responder panicked"))??;
    rtts.sort_by(f64::total_cmp);
    let pct = |p: f64| rtts[((rtts.len() - 1) as f64 * p) as usize];
    report.metric("nats.rtt_p50_us", pct(0.5));
    report.metric("nats.rtt_p99_us", pct(0.99));

    // One-way throughput; the receiver counts and checks the order.
    let mut inbox = server.subscribe(NUCLEUS)?;
    let receiver = std::thread::spawn(move || -> Result<(u64, Duration)> {
        let mut got = 0u64;
        let mut first = None;
        while got < messages {
            match server.recv(&mut inbox, Duration::from_secs(2))? {
                Some(m) => {
                    first.get_or_insert_with(Instant::now);
                    ensure!(
                        m.envelope.seq == got,
                        "message {got} came as {}",
                        m.envelope.seq
                    );
                    got += 1;
                }
                None => break,
            }
        }
        Ok((got, first.map_or(Duration::ZERO, |t| t.elapsed())))
    });
    let t = Instant::now();
    for i in 0..messages {
        let mut e = tick(i);
        e.to = NUCLEUS;
        client.publish(&e)?;
    }
    client.flush()?;
    let sent = t.elapsed();
    let (got, span) = receiver
        .join()
        .map_err(|_| anyhow::anyhow!("the receiver panicked"))??;
    let secs = sent.max(span).as_secs_f64();
    report.metric("nats.msgs_per_s", got as f64 / secs);
    report.metric("nats.lost", (messages - got) as f64);
    report.notes.push(format!(
        "nats: {url}, {round_trips} round trips one at a time, {messages} one-way Tick envelopes \
         (wire version {}); both connections in this process",
        ermes::wire::VERSION
    ));
    Ok(())
}
