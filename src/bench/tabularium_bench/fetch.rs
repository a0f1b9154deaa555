//! The fetch metrics of `ultraport bench tabularium`: a Primum Tabularium on loopback serving 2 000
//! records of ~16 KiB, fetched whole by `remote::Client::ensure` into a new (cold) local store.
//!
//! The records form a tree of fan-out 4 from one root, so the client discovers them as it goes, as it
//! would a world; the time includes the one durable transaction that stores them.
//! - `fetch_mb_per_s`: record bytes fetched, verified and stored per second (MB = 10^6 bytes).
//! - `fetch_records_per_s`: records per second; `fetch_walk_records_per_s` the same without the
//!   store's transaction (the requests, the checks and the decoding: what the network path costs,
//!   apart from the disk's `fsync`); `fetch_requests`: the HTTP requests made (batches, and single
//!   `GET`s where one record was missing).

use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::{Result, ensure};
use tabularium::remote::{self, Client};
use tabularium::{DataEntry, DataKind, Record, Reference, Serial, Store, Version};

use super::Report;

const RECORDS: u64 = 2_000;
const FAN: u64 = 4;
const DATA_BYTES: usize = 16 * 1024;

fn record(i: u64) -> Record {
    let mut r = Record::new(Serial(i + 1), "fetchbench", &format!("F{i}"));
    // Bytes that do not repeat, as images and meshes would not.
    let mut s = i.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let bytes = (0..DATA_BYTES)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 24) as u8
        })
        .collect();
    r.data.push(DataEntry {
        name: "mesh.bin".into(),
        kind: DataKind::Mesh,
        bytes,
    });
    r.references = (FAN * i + 1..=FAN * i + FAN)
        .filter(|&c| c < RECORDS)
        .map(|c| Reference {
            serial: Serial(c + 1),
            pinned: None,
        })
        .collect();
    r
}

pub fn run(report: &mut Report, dir: &Path, quick: bool) -> Result<()> {
    let reps = if quick { 2 } else { 5 };
    let server_store = Store::open(&dir.join("fetch-server.redb"))?;
    let records: Vec<Record> = (0..RECORDS).map(record).collect();
    server_store.put_many(&records)?;
    drop(records);
    let server = remote::spawn(server_store, "127.0.0.1:0")?;

    let mut times: Vec<Duration> = Vec::new();
    let mut walks: Vec<Duration> = Vec::new();
    let (mut bytes, mut requests) = (0, 0);
    for rep in 0..reps {
        let path = dir.join(format!("fetch-local-{rep}.redb"));
        let local = Store::open(&path)?;
        let client = Client::new(&server.url(), &local)?;
        let t = Instant::now();
        let got = client.ensure(Serial(1), Version::Latest)?;
        times.push(t.elapsed());
        walks.push(t.elapsed().saturating_sub(got.store_time));
        requests = got.requests;
        ensure!(
            got.fetched.len() as u64 == RECORDS && got.cached == 0,
            "fetched {} of {RECORDS} records",
            got.fetched.len()
        );
        bytes = got.bytes;
        drop(client);
        drop(local);
        let _ = std::fs::remove_file(&path);
    }
    server.stop()?;
    times.sort();
    walks.sort();
    let t = times[times.len() / 2].as_secs_f64();
    let walk = walks[walks.len() / 2].as_secs_f64();
    report.metric("fetch_mb_per_s", bytes as f64 / 1e6 / t);
    report.metric("fetch_records_per_s", RECORDS as f64 / t);
    report.metric("fetch_walk_records_per_s", RECORDS as f64 / walk);
    report.metric("fetch_requests", requests as f64);
    report.notes.push(format!(
        "fetch: {RECORDS} records ({:.1} MB) in a fan-out-{FAN} tree from a loopback server, \
         8 requests in flight ({requests} requests: batches of up to 256), cold local store, one \
         durable transaction; median of {reps}",
        bytes as f64 / 1e6
    ));
    Ok(())
}
