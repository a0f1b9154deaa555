//! `ultraport bench tabularium`: the local record store (redb file in a temp folder).
//!
//! Metrics:
//! - `write_records_per_s`: records stored per second through `Store::put_many`, 1 000 records per
//!   transaction, each transaction committed with `Durability::Immediate` (fsync).
//! - `write_single_records_per_s`: one `Store::put` (one durable transaction) per record.
//! - `read_records_per_s`: random `get(serial, Latest)` of the 100 000-record store, each decoded and
//!   checksummed, through one `Snapshot` (a consistent read transaction); target >= 200 000.
//! - `read_txn_each_records_per_s`: the same through `Store::get`, which opens a read transaction per
//!   call.
//! - `cold_open_100k_ms`: `Store::open` of an existing 100 000-record file plus the first `get`, in a
//!   fresh `Store` (the OS page cache is not dropped); target < 100 ms.
//! - `fetch_mb_per_s`, `fetch_records_per_s`, `fetch_walk_records_per_s`: fetching 2 000 records of ~16 KiB from a Primum
//!   Tabularium on loopback into a cold local store (`fetch.rs`).
//! - `flighthelmet_import_ms`: `ultraport import` of the FlightHelmet glTF model into a fresh store
//!   (`gltf_import.rs`).
//!
//! Records are 100 000 small tabulae (~300 bytes: a short source, one 128-byte data item, one
//! reference). `--quick` does fewer reads and repetitions, and fewer single puts; the store is the same
//! size, so `cold_open_100k_ms` means the same in both modes.

use std::time::Instant;

use anyhow::Result;
use tabularium::{DataEntry, DataKind, Procedural, Record, Reference, Serial, Store, Version};

use super::{Report, median_time};

mod fetch;
mod gltf_import;

const N: u64 = 100_000;
const BATCH: usize = 1_000;

fn record(i: u64) -> Record {
    let mut r = Record::new(Serial(i + 1), "bench", &format!("T{i}"));
    r.procedural = Some(Procedural {
        source_path: format!("bench/T{i}.c"),
        source: format!("void _new_() {{ /* tabula {i} */ }}\n"),
        compiled: None,
    });
    r.data.push(DataEntry {
        name: "tex.png".into(),
        kind: DataKind::Texture,
        bytes: vec![(i & 0xff) as u8; 128],
    });
    r.references.push(Reference {
        serial: Serial(i / 2 + 1),
        pinned: None,
    });
    r
}

/// A small deterministic PRNG (xorshift64*).
fn next(state: &mut u64) -> u64 {
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    state.wrapping_mul(0x2545_f491_4f6c_dd1d)
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("tabularium", quick);
    let dir = super::TempDir::new("tabularium")?;
    let path = dir.0.join("bench.redb");
    let reps = if quick { 3 } else { 7 };
    let reads: u64 = if quick { 50_000 } else { 500_000 };
    let singles: u64 = if quick { 50 } else { 300 };

    // Writes, in durable batches.
    let records: Vec<Record> = (0..N).map(record).collect();
    let store = Store::open(&path)?;
    let t = Instant::now();
    for chunk in records.chunks(BATCH) {
        store.put_many(chunk)?;
    }
    let write = N as f64 / t.elapsed().as_secs_f64();
    report.metric("write_records_per_s", write);
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    report.metric("store_file_mb_100k", bytes as f64 / 1e6);

    // Single durable puts (new versions of existing serials).
    let t = Instant::now();
    for i in 0..singles {
        let mut r = record(i);
        r.name.push('x');
        store.put(&r)?;
    }
    report.metric(
        "write_single_records_per_s",
        singles as f64 / t.elapsed().as_secs_f64(),
    );

    // Reads through one snapshot.
    let mut failures = 0u64;
    let snap = store.snapshot()?;
    let t = median_time(reps, || {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..reads {
            let serial = Serial(next(&mut s) % N + 1);
            match snap.get(serial, Version::Latest) {
                Ok(Some(r)) => {
                    std::hint::black_box(r.version);
                }
                _ => failures += 1,
            }
        }
    });
    report.metric("read_records_per_s", reads as f64 / t.as_secs_f64());
    drop(snap);

    let txn_reads = reads / 5;
    let t = median_time(reps, || {
        let mut s = 0x1234_5678_9abc_def1u64;
        for _ in 0..txn_reads {
            let serial = Serial(next(&mut s) % N + 1);
            match store.get(serial, Version::Latest) {
                Ok(Some(r)) => {
                    std::hint::black_box(r.version);
                }
                _ => failures += 1,
            }
        }
    });
    report.metric(
        "read_txn_each_records_per_s",
        txn_reads as f64 / t.as_secs_f64(),
    );
    drop(store);
    anyhow::ensure!(failures == 0, "{failures} reads failed");

    // Cold open of the 100k store.
    let mut opens = Vec::new();
    for _ in 0..reps {
        let t = Instant::now();
        let store = Store::open(&path)?;
        let got = store.get(Serial(N / 2), Version::Latest)?;
        opens.push(t.elapsed().as_secs_f64() * 1e3);
        anyhow::ensure!(got.is_some(), "record missing after reopen");
        drop(store);
    }
    opens.sort_by(f64::total_cmp);
    report.metric("cold_open_100k_ms", opens[opens.len() / 2]);

    fetch::run(&mut report, &dir.0, quick)?;
    gltf_import::run(&mut report, &dir.0, quick)?;

    report.notes.push(format!(
        "{N} records, {BATCH} per durable transaction; {reads} snapshot reads; {singles} single puts; \
         median of {reps}; store in {}",
        std::env::temp_dir().display()
    ));
    report.notes.push(
        "cold open does not drop the OS page cache; targets: read_records_per_s >= 200000, \
         cold_open_100k_ms < 100"
            .into(),
    );
    Ok(report)
}
