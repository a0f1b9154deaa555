//! The Primum Tabularium server and client over real loopback HTTP (`127.0.0.1:0`).
//!
//! The normal cases run `tabularium::remote::spawn` over a real store. The failure cases run small axum
//! servers of their own (`misbehaving`) that serve the same store's records but tamper with the bytes,
//! send another record, fail with 5xx first, or answer slowly while counting requests in flight.

#[path = "remote/cache.rs"]
mod cache;
mod support;

use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use support::{Mode, World, misbehaving, quick, serve, temp_store};
use tabularium::remote::{Client, RemoteError};
use tabularium::{Serial, Store, Version};

/// Local store contents, as `(serial, version) -> bytes`.
fn contents(store: &Store) -> Vec<((u64, u64), Vec<u8>)> {
    let snap = store.snapshot().expect("snapshot");
    let mut out = Vec::new();
    for l in store.list().expect("list") {
        for v in store.versions(l.serial).expect("versions") {
            let bytes = snap
                .get_bytes(l.serial, Version::Exact(v))
                .expect("get")
                .expect("present");
            out.push(((l.serial.0, v), bytes));
        }
    }
    out
}

#[test]
fn fetches_the_closure_pinned_and_latest_then_works_offline() {
    let world = World::build();
    let closure = [(1, 1), (10, 1), (10, 2), (20, 1), (21, 1)];
    let expected: Vec<_> = contents(&world.open())
        .into_iter()
        .filter(|(k, _)| closure.contains(k))
        .collect();
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    let report = client
        .ensure(Serial(1), Version::Latest)
        .expect("ensure world");
    // world -> car (wheel latest = v2), truck (wheel pinned v1), and the world's own pin of car v1.
    let want: Vec<(Serial, u64)> = closure.iter().map(|&(s, v)| (Serial(s), v)).collect();
    assert_eq!(report.fetched, want, "{report:?}");
    assert_eq!(report.root, (Serial(1), 1));
    assert_eq!(report.cached, 0);
    assert!(report.bytes > 0);
    // Byte for byte what the server stores, and the local store is consistent.
    assert_eq!(contents(&local), expected);
    assert_eq!(local.versions(Serial(10)).expect("versions"), [1, 2]);
    let wheel = local.get(Serial(10), Version::Latest).expect("get");
    assert_eq!(wheel.map(|w| w.version), Some(2), "latest is the highest");
    let verify = local.verify().expect("verify");
    assert!(verify.problems.is_empty(), "{:?}", verify.problems);

    // Offline: the server is gone, the closure comes from the cache.
    drop(server);
    let offline = Client::new(&world_url_after_stop(), &local).expect("client");
    let again = offline
        .ensure(Serial(1), Version::Latest)
        .expect("cached closure needs no server");
    assert!(again.fetched.is_empty(), "{again:?}");
    assert_eq!(again.cached, 5);
    assert_eq!(again.root, (Serial(1), 1));
    // A pinned version that is cached works offline too.
    let pinned = offline
        .ensure(Serial(10), Version::Exact(1))
        .expect("cached pin");
    assert_eq!(pinned.root, (Serial(10), 1));
}

/// A URL where nothing listens (a port just released).
fn world_url_after_stop() -> String {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    let addr = l.local_addr().expect("addr");
    drop(l);
    format!("http://{addr}")
}

#[test]
fn a_partly_cached_closure_fetches_only_what_is_missing() {
    let world = World::build();
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    let car = client.ensure(Serial(20), Version::Latest).expect("car");
    assert_eq!(car.fetched, [(Serial(10), 2), (Serial(20), 1)]);
    let all = client.ensure(Serial(1), Version::Latest).expect("world");
    assert_eq!(
        all.fetched,
        [(Serial(1), 1), (Serial(10), 1), (Serial(21), 1)]
    );
    assert_eq!(all.cached, 2, "car and wheel v2 came from the store");
}

#[test]
fn the_server_answers_records_versions_and_errors() {
    let world = World::build();
    let stored: Vec<Vec<u8>> = {
        let snap = world.open().snapshot().expect("snap");
        [1, 2]
            .iter()
            .map(|&v| {
                snap.get_bytes(Serial(10), Version::Exact(v))
                    .expect("get")
                    .expect("present")
            })
            .collect()
    };
    let server = serve(&world);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("runtime");
    rt.block_on(async {
        let get = |path: String| {
            let url = format!("{}{path}", server.url());
            async move { reqwest::get(url).await.expect("request") }
        };
        for (path, version) in [("/v1/records/10/latest", 2u64), ("/v1/records/10/1", 1)] {
            let resp = get(path.to_string()).await;
            assert_eq!(resp.status(), 200, "{path}");
            let header = |name: &str| {
                resp.headers()
                    .get(name)
                    .and_then(|v| v.to_str().ok())
                    .map(str::to_string)
                    .unwrap_or_default()
            };
            let sha = header("x-tabula-sha256");
            assert_eq!(header("x-tabula-version"), version.to_string());
            assert_eq!(header("x-tabula-serial"), "10");
            let body = resp.bytes().await.expect("body");
            let stored = &stored[version as usize - 1];
            assert_eq!(body.as_ref(), stored.as_slice(), "served as stored");
            assert_eq!(sha, support::sha256_hex(stored));
        }
        let resp = get("/v1/records/10/versions".into()).await;
        assert_eq!(resp.status(), 200);
        let json: serde_json::Value =
            serde_json::from_slice(&resp.bytes().await.expect("body")).expect("json");
        assert_eq!(
            json,
            serde_json::json!({"serial": 10, "latest": 2, "versions": [1, 2]})
        );
        for (path, status, says) in [
            (
                "/v1/records/999/latest",
                404,
                "tabula #999 (latest) is not in",
            ),
            ("/v1/records/10/7", 404, "tabula #10 (v7) is not in"),
            ("/v1/records/999/versions", 404, "#999"),
            ("/v1/records/ten/latest", 400, "`ten` is not a serial"),
            ("/v1/records/10/newest", 400, "`newest` is not a version"),
        ] {
            let resp = get(path.to_string()).await;
            assert_eq!(resp.status(), status, "{path}");
            let text = resp.text().await.expect("text");
            assert!(text.contains(says), "{path}: {text}");
        }
    });
}

#[test]
fn a_serial_that_does_not_exist_is_a_clear_error() {
    let world = World::build();
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    let err = client
        .ensure(Serial(999), Version::Latest)
        .expect_err("missing");
    assert!(
        matches!(&err, RemoteError::NotFound { serial: Serial(999), version: Version::Latest, url }
            if url.ends_with("/v1/records/999/latest")),
        "{err:?}"
    );
    let text = err.to_string();
    assert!(
        text.contains("#999") && text.contains(&server.url()),
        "{text}"
    );
    let err = client
        .ensure(Serial(10), Version::Exact(7))
        .expect_err("no v7");
    assert!(
        err.to_string()
            .contains("tabula #10 (v7) does not exist on http://127.0.0.1:")
    );
    // A record whose reference dangles on the server: nothing of its closure is stored.
    let err = client
        .ensure(Serial(30), Version::Latest)
        .expect_err("dangling");
    assert!(err.to_string().contains("#404"), "{err}");
    assert_eq!(local.record_count().expect("count"), 0);
}

#[test]
fn wrong_bytes_are_refused_and_nothing_is_stored() {
    let world = World::build();
    let bad = misbehaving(&world, Mode::FlipByteOf(10));
    let (_dir, local) = temp_store();
    // Record by record (the batch path is the next test's).
    let options = tabularium::remote::Options {
        batch: 0,
        ..quick()
    };
    let client = Client::with_options(&bad.server.url(), &local, options).expect("client");
    let err = client
        .ensure(Serial(1), Version::Latest)
        .expect_err("tampered");
    assert!(
        matches!(&err, RemoteError::HashMismatch { serial: Serial(10), url, .. }
            if url.starts_with(&bad.server.url())),
        "{err:?}"
    );
    let text = err.to_string();
    assert!(
        text.contains("tabula #10")
            && text.contains("sha256 mismatch")
            && text.contains("/v1/records/10/"),
        "{text}"
    );
    assert_eq!(local.record_count().expect("count"), 0, "nothing stored");
}

#[test]
fn a_damaged_batch_entry_is_refused_and_nothing_is_stored() {
    let world = World::build();
    let bad = misbehaving(&world, Mode::FlipByteOf(10));
    let (_dir, local) = temp_store();
    // One request at a time: the walk is then the same on every run, and #10 comes in a batch
    // (with requests in flight, it could be left alone and fetched by its own GET).
    let options = tabularium::remote::Options {
        batch: 64,
        concurrency: 1,
        ..quick()
    };
    let client = Client::with_options(&bad.server.url(), &local, options).expect("client");
    let err = client
        .ensure(Serial(1), Version::Latest)
        .expect_err("tampered");
    let text = err.to_string();
    assert!(
        matches!(
            &err,
            RemoteError::HashMismatch {
                serial: Serial(10),
                check: "crc32",
                ..
            }
        ),
        "{err:?}"
    );
    assert!(
        text.contains("tabula #10") && text.contains("crc32 mismatch"),
        "{text}"
    );
    assert_eq!(local.record_count().expect("count"), 0, "nothing stored");
}

#[test]
fn another_record_than_the_one_asked_for_is_refused() {
    let world = World::build();
    let bad = misbehaving(
        &world,
        Mode::ServeInstead {
            asked: 21,
            sent: 20,
        },
    );
    let (_dir, local) = temp_store();
    let client = Client::with_options(&bad.server.url(), &local, quick()).expect("client");
    let err = client
        .ensure(Serial(1), Version::Latest)
        .expect_err("wrong record");
    assert!(
        matches!(
            &err,
            RemoteError::WrongRecord {
                serial: Serial(21),
                found_serial: Serial(20),
                ..
            }
        ),
        "{err:?}"
    );
    assert_eq!(local.record_count().expect("count"), 0);
}

#[test]
fn a_corrupt_record_on_the_server_is_a_decode_error() {
    let world = World::build();
    world.corrupt(Serial(20), 1);
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    let err = client
        .ensure(Serial(1), Version::Latest)
        .expect_err("corrupt");
    assert!(
        matches!(
            &err,
            RemoteError::Decode {
                serial: Serial(20),
                ..
            }
        ),
        "{err:?}"
    );
    let text = err.to_string();
    assert!(
        text.contains("tabula #20") && text.contains("does not decode") && text.contains("crc32"),
        "{text}"
    );
    assert_eq!(local.record_count().expect("count"), 0);
}

#[test]
fn server_errors_are_retried_with_backoff_then_succeed() {
    let world = World::build();
    let bad = misbehaving(&world, Mode::FailFirst(2));
    let (_dir, local) = temp_store();
    let client = Client::with_options(&bad.server.url(), &local, quick()).expect("client");
    let t = Instant::now();
    let report = client.ensure(Serial(20), Version::Latest).expect("retried");
    assert_eq!(report.fetched.len(), 2);
    assert_eq!(report.retries, 4, "two retries for each of two records");
    // Backoff 10 ms then 20 ms before the third try of each record; the wheel is found only once
    // the car has arrived, so the two wait one after the other.
    assert!(
        t.elapsed() >= Duration::from_millis(60),
        "{:?}",
        t.elapsed()
    );
    assert_eq!(bad.state.requests.load(Ordering::SeqCst), 6);
}

#[test]
fn retries_are_bounded_for_5xx_and_for_connection_errors() {
    let world = World::build();
    let bad = misbehaving(&world, Mode::FailFirst(u32::MAX));
    let (_dir, local) = temp_store();
    let client = Client::with_options(&bad.server.url(), &local, quick()).expect("client");
    let err = client
        .ensure(Serial(10), Version::Latest)
        .expect_err("always 503");
    assert!(
        matches!(&err, RemoteError::Unreachable { serial: Serial(10), attempts: 3, last, .. }
            if last.contains("503")),
        "{err:?}"
    );
    assert_eq!(bad.state.requests.load(Ordering::SeqCst), 3, "bounded");

    let nowhere = world_url_after_stop();
    let client = Client::with_options(&nowhere, &local, quick()).expect("client");
    let t = Instant::now();
    let err = client
        .ensure(Serial(10), Version::Latest)
        .expect_err("no server");
    assert!(
        matches!(&err, RemoteError::Unreachable { attempts: 3, url, .. } if url.starts_with(&nowhere)),
        "{err:?}"
    );
    assert!(t.elapsed() >= Duration::from_millis(30), "backoff slept");
    assert!(
        err.to_string().contains("gave up after 3 attempt(s)"),
        "{err}"
    );
    assert_eq!(local.record_count().expect("count"), 0);
}

#[test]
fn a_reference_cycle_terminates_and_stores_all() {
    let world = World::build();
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    // 40 -> 41 -> 42 -> 40 (unpinned), 42 -> 40 v1 (pinned), 41 -> 41 (itself).
    let report = client.ensure(Serial(41), Version::Latest).expect("cycle");
    assert_eq!(
        report.fetched,
        [(Serial(40), 1), (Serial(41), 1), (Serial(42), 1)]
    );
    let verify = local.verify().expect("verify");
    assert!(verify.problems.is_empty(), "{:?}", verify.problems);
    let again = client.ensure(Serial(40), Version::Latest).expect("cached");
    assert_eq!((again.fetched.len(), again.cached), (0, 3));
}

#[test]
fn independent_records_are_fetched_concurrently_within_the_bound() {
    let world = World::build();
    let bad = misbehaving(&world, Mode::Slow(Duration::from_millis(30)));
    let (_dir, local) = temp_store();
    let mut options = quick();
    options.concurrency = 4;
    let client = Client::with_options(&bad.server.url(), &local, options).expect("client");
    let t = Instant::now();
    let report = client.ensure(Serial(50), Version::Latest).expect("fan");
    assert_eq!(report.fetched.len(), 1 + support::FAN as usize);
    let max = bad.state.max_in_flight.load(Ordering::SeqCst);
    assert!((2..=4).contains(&max), "max in flight {max}");
    // 33 requests of 30 ms each, 4 at a time, is well under their 990 ms one by one.
    assert!(
        t.elapsed() < Duration::from_millis(900),
        "{:?}",
        t.elapsed()
    );
}

#[test]
fn bad_urls_are_refused() {
    let (_dir, local) = temp_store();
    for url in ["ftp://example.invalid", "not a url", "http://h/?q=1"] {
        let err = Client::new(url, &local).expect_err(url);
        assert!(matches!(err, RemoteError::BadUrl { .. }), "{url}: {err:?}");
    }
}

#[test]
fn the_legion_list_names_every_legion_and_its_serials() {
    let world = World::build();
    {
        let store = Store::open(&world.path).expect("open");
        let channel = tabularium::Record::new(Serial(77), "channel_7", "Channel");
        store
            .put_legion("channel_7", "", &[channel])
            .expect("a legion");
    }
    let expected = world.open().legions().expect("local legions");
    assert_eq!(expected.get("channel_7"), Some(&vec![Serial(77)]));
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::new(&server.url(), &local).expect("client");
    assert_eq!(client.legions().expect("legions"), expected);
    // A server without the route answers 404: a clear listing error naming the URL.
    let url = world_url_after_stop();
    let client = Client::with_options(&url, &local, quick()).expect("client");
    let err = client.legions().expect_err("nothing listens");
    assert!(matches!(err, RemoteError::Listing { .. }), "{err}");
    assert!(err.to_string().contains("/v1/legions"), "{err}");
}
