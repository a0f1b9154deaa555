//! `ultraport bench ermes`: the message bus in process, the wire format, and replay speed.
//!
//! Metrics: `bus_1to1_msgs_per_s` (one producer, one consumer, small messages, one core),
//! `bus_1toN_msgs_per_s` (one producer round-robin over 64 destinations), `encode_mb_per_s`,
//! `encode_msgs_per_s`, `decode_mb_per_s`, `decode_msgs_per_s` (a realistic mix recorded from channel 1),
//! `latency_p50_ns`, `latency_p99_ns` (post to receipt, the consumer polling after every post; the
//! `latency_batch64_*` pair drains every 64 posts, so it includes queueing behind the batch), and
//! `replay_speedup` (simulated seconds of a one-minute recording of channel 1 replayed per wall second,
//! without rendering; target >= 50).

use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use ermes::{Address, Bus, Envelope, InstanceId, LogReader, LogWriter, Message, Subsystem, Tick};

use super::{Report, median_time};

const NUCLEUS: Address = Address::Subsystem(Subsystem::Nucleus);

fn tick(frame: u64) -> Message {
    Message::Tick(Tick {
        frame,
        time_s: frame as f64 * 0.02,
    })
}

fn bus_throughput(destinations: u32, n: u64, reps: usize) -> f64 {
    let addrs: Vec<Address> = (0..destinations)
        .map(|i| Address::Tabula(InstanceId(i)))
        .collect();
    let mut bus = Bus::new(1 << 16);
    for a in &addrs {
        bus.register(*a);
    }
    let batch = 1024u64;
    let t = median_time(reps, || {
        let mut received = 0u64;
        let mut i = 0u64;
        while i < n {
            for k in 0..batch {
                let to = addrs[((i + k) % u64::from(destinations)) as usize];
                if bus.post(NUCLEUS, to, tick(i + k)).is_err() {
                    return;
                }
            }
            for a in &addrs {
                while let Some(e) = bus.recv(*a) {
                    received += std::hint::black_box(e.seq) & 1;
                }
            }
            i += batch;
        }
        std::hint::black_box(received);
    });
    n as f64 / t.as_secs_f64()
}

/// Post-to-receipt latency percentiles (p50, p99) in ns, the consumer draining every `batch` posts.
fn latency(n: usize, batch: usize) -> (f64, f64) {
    let to = Address::Tabula(InstanceId(1));
    let mut bus = Bus::new(1 << 16);
    bus.register(to);
    let origin = Instant::now();
    let mut lat = Vec::with_capacity(n);
    for i in 0..n {
        let sent = origin.elapsed().as_nanos() as u64;
        let _ = bus.post(NUCLEUS, to, tick(sent));
        if i % batch == batch - 1 {
            while let Some(e) = bus.recv(to) {
                if let Message::Tick(t) = e.body {
                    lat.push(origin.elapsed().as_nanos() as u64 - t.frame);
                }
            }
        }
    }
    lat.sort_unstable();
    let pct = |p: f64| {
        lat.get(((lat.len() as f64 - 1.0) * p) as usize)
            .copied()
            .unwrap_or(0) as f64
    };
    (pct(0.5), pct(0.99))
}

/// Records `frames` frames of channel 1 in memory, without rendering.
fn record_channel(frames: u64) -> Result<Vec<Envelope>> {
    let mut records = Vec::new();
    let dir = Path::new("channels/001-boxes");
    ultraport::session::play_session(
        dir,
        nucleus::Channel::load(dir)?,
        frames,
        (None, None),
        ultraport::session::PlayOptions::default(),
        &mut |e| {
            records.push(e);
            Ok(())
        },
        &mut |_, _, _| Ok(()),
    )?;
    Ok(records)
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("ermes", quick);
    let (n, reps) = if quick {
        (1u64 << 18, 3)
    } else {
        (1u64 << 22, 7)
    };
    report.metric("bus_1to1_msgs_per_s", bus_throughput(1, n, reps));
    report.metric("bus_1toN_msgs_per_s", bus_throughput(64, n, reps));
    let samples = if quick { 1 << 16 } else { 1 << 20 };
    let (p50, p99) = latency(samples, 1);
    report.metric("latency_p50_ns", p50);
    report.metric("latency_p99_ns", p99);
    let (p50, p99) = latency(samples, 64);
    report.metric("latency_batch64_p50_ns", p50);
    report.metric("latency_batch64_p99_ns", p99);

    // The wire format, on a realistic mix: a recorded session of channel 1.
    let fps = 2.0;
    let minute_frames = (60.0 * fps) as u64;
    let records = record_channel(minute_frames)?;
    let mut bytes = Vec::new();
    let encode = median_time(reps, || {
        let mut w = LogWriter::new(Vec::with_capacity(bytes.capacity())).expect("in-memory header");
        for r in &records {
            let _ = w.write(r);
        }
        bytes = w.finish().unwrap_or_default();
    });
    let mb = bytes.len() as f64 / 1e6;
    report.metric("log_bytes", bytes.len() as f64);
    report.metric("log_messages", records.len() as f64);
    report.metric("encode_mb_per_s", mb / encode.as_secs_f64());
    report.metric(
        "encode_msgs_per_s",
        records.len() as f64 / encode.as_secs_f64(),
    );
    let decode = median_time(reps, || {
        if let Ok(r) = LogReader::new(&bytes[..]) {
            std::hint::black_box(r.filter_map(Result::ok).count());
        }
    });
    report.metric("decode_mb_per_s", mb / decode.as_secs_f64());
    report.metric(
        "decode_msgs_per_s",
        records.len() as f64 / decode.as_secs_f64(),
    );

    // Replay of a one-minute recording, checked, without rendering.
    let mut failure = None;
    let replay = median_time(if quick { 1 } else { 3 }, || {
        if let Err(e) = crate::replay::run(&records, None) {
            failure = Some(e);
        }
    });
    if let Some(e) = failure {
        return Err(e.context("replaying the benchmark recording"));
    }
    report.metric("replay_one_minute_s", replay.as_secs_f64());
    report.metric("replay_speedup", 60.0 / replay.as_secs_f64());
    report.notes.push(format!(
        "replay: {} frames of channel 1 at {fps} fps = 60 s of simulation, {} records",
        minute_frames,
        records.len()
    ));
    Ok(report)
}
