//! `ultraport bench ermes --bus nats://HOST:PORT`: Ermes over a NATS server, next to the in-process
//! figures of the same report (`ermes_bench.rs`).
//!
//! Metrics (`nats.` prefix), two connections of this process to the server (subjects under a prefix
//! of their own, so a shared server's other traffic is not read):
//! - `nats.rtt_p50_us`, `nats.rtt_p99_us`: round trips of a small envelope (a `Tick`), request and
//!   reply, one at a time, answered by a thread on the second connection;
//! - `nats.msgs_per_s`: one-way throughput of the same envelopes, published by one connection and
//!   received, decoded and checked by the other; `nats.lost` the ones that did not arrive;
//! - `nats.ultranauts.*`: 100 simulated ultranauts moving in one world for a minute ([`ultranauts`]).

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
    // (A receiver that falls behind by more than an inbox loses messages: NATS's slow-consumer
    // policy. They are counted in `nats.lost`, and the order of the rest is checked.)
    let receiver = std::thread::spawn(move || -> Result<(u64, Duration)> {
        let (mut got, mut next) = (0u64, 0u64);
        let mut first = None;
        while next < messages {
            match server.recv(&mut inbox, Duration::from_secs(2))? {
                Some(m) => {
                    first.get_or_insert_with(Instant::now);
                    ensure!(
                        m.envelope.seq >= next,
                        "message {} came after {next}",
                        m.envelope.seq
                    );
                    next = m.envelope.seq + 1;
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
    ultranauts(report, url, &auth, &prefix, quick)
}

/// Ultranauts of the load test, their position rate, and the seconds it lasts.
const ULTRANAUTS: usize = 100;
const RATE_HZ: f64 = 25.0;

/// `ULTRANAUTS` clients, each on its own connection, moving for a minute (`--quick`: 3 s): each
/// publishes its avatar's position `RATE_HZ` times a second to the world's avatar group and receives
/// everyone's (so each sees the others move). Metrics: `nats.ultranauts.delivered_per_s` (envelopes
/// received by all, per second), `.latency_p50_ms`, `.latency_p99_ms` (publish to receipt, one
/// clock: all in this process), `.dropped` (expected deliveries that never came),
/// `.duplicates`.
fn ultranauts(
    report: &mut Report,
    url: &str,
    auth: &NatsAuth,
    prefix: &str,
    quick: bool,
) -> Result<()> {
    let seconds = if quick { 3.0 } else { 60.0 };
    let group = Address::Group(1);
    let start = Instant::now();
    let buses: Vec<NatsBus> = (0..ULTRANAUTS)
        .map(|_| NatsBus::connect(url, auth, prefix).with_context(|| format!("NATS at {url}")))
        .collect::<Result<_>>()?;
    let mut inboxes = Vec::new();
    for bus in &buses {
        inboxes.push(bus.subscribe(group)?);
    }
    // Everyone subscribed before anyone moves.
    let begin = Instant::now() + Duration::from_millis(200);
    let sends = (seconds * RATE_HZ) as u64;
    let threads: Vec<_> = buses
        .into_iter()
        .zip(inboxes)
        .enumerate()
        .map(|(i, (bus, mut inbox))| {
            std::thread::spawn(move || -> Result<(Vec<f64>, u64, u64)> {
                let me = Address::Tabula(ermes::InstanceId(1000 + i as u32));
                let mut latencies = Vec::new();
                let mut sent = 0u64;
                let period = Duration::from_secs_f64(1.0 / RATE_HZ);
                // Each starts at its own phase of the period, as independent people would.
                let mut next = begin + period.mul_f64(i as f64 / ULTRANAUTS as f64);
                let end = begin + period.mul_f64(sends as f64) + Duration::from_secs(2);
                loop {
                    let now = Instant::now();
                    if sent < sends && now >= next {
                        let stamp = start.elapsed().as_nanos() as u64;
                        let mut payload = stamp.to_le_bytes().to_vec();
                        payload.extend_from_slice(&(sent as f32).to_le_bytes());
                        bus.publish(&Envelope {
                            seq: sent,
                            from: me,
                            to: group,
                            body: Message::User { kind: 1, payload },
                        })?;
                        sent += 1;
                        next += period;
                        continue;
                    }
                    if now >= end {
                        break;
                    }
                    let wait = if sent < sends { next - now } else { end - now };
                    if let Some(m) = bus.recv(&mut inbox, wait)?
                        && let Message::User { payload, .. } = &m.envelope.body
                        && let Some(b) = payload.get(..8)
                    {
                        let mut t = [0u8; 8];
                        t.copy_from_slice(b);
                        let sent_at = u64::from_le_bytes(t);
                        let now = start.elapsed().as_nanos() as u64;
                        latencies.push(now.saturating_sub(sent_at) as f64 / 1e6);
                    }
                }
                Ok((latencies, inbox.duplicates(), inbox.rejected()))
            })
        })
        .collect();
    let mut all = Vec::new();
    let (mut duplicates, mut rejected) = (0, 0);
    for t in threads {
        let (l, d, r) = t
            .join()
            .map_err(|_| anyhow::anyhow!("an ultranaut thread panicked"))??;
        all.extend(l);
        duplicates += d;
        rejected += r;
    }
    all.sort_by(f64::total_cmp);
    let expected = (ULTRANAUTS * ULTRANAUTS) as u64 * sends;
    let pct = |p: f64| {
        all.get(((all.len().max(1) - 1) as f64 * p) as usize)
            .copied()
            .unwrap_or(f64::NAN)
    };
    report.metric("nats.ultranauts.count", ULTRANAUTS as f64);
    report.metric("nats.ultranauts.seconds", seconds);
    report.metric(
        "nats.ultranauts.delivered_per_s",
        all.len() as f64 / seconds,
    );
    report.metric("nats.ultranauts.latency_p50_ms", pct(0.5));
    report.metric("nats.ultranauts.latency_p99_ms", pct(0.99));
    report.metric(
        "nats.ultranauts.dropped",
        expected.saturating_sub(all.len() as u64) as f64,
    );
    report.metric("nats.ultranauts.duplicates", duplicates as f64);
    report.metric("nats.ultranauts.rejected", rejected as f64);
    report.notes.push(format!(
        "nats: {ULTRANAUTS} ultranauts on their own connections, each publishing its position \
         {RATE_HZ} times a second to the avatar group and receiving all of them, for {seconds} s"
    ));
    Ok(())
}
