//! The test world (a store of tabulae with versions, pins, a cycle and a fan) and servers over it:
//! the real one, and small axum routers that misbehave on purpose.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::Router;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use redb::ReadableTable;
use sha2::Digest;
use tabularium::remote::{Options, RunningServer, server};
use tabularium::{DataEntry, DataKind, Record, Reference, Serial, Store, Version};

/// Leaves under the fan tabula (serial 50 references 51..=50+FAN).
pub const FAN: u64 = 32;

pub fn temp_store() -> (tempfile::TempDir, Store) {
    let dir = tempfile::tempdir().expect("tempdir");
    let store = Store::open(&dir.path().join("local.redb")).expect("open");
    (dir, store)
}

pub fn sha256_hex(bytes: &[u8]) -> String {
    sha2::Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Quick retries for tests: 3 tries, 10 ms then 20 ms.
pub fn quick() -> Options {
    Options {
        attempts: 3,
        backoff: Duration::from_millis(10),
        max_backoff: Duration::from_millis(40),
        timeout: Duration::from_secs(10),
        connect_timeout: Duration::from_secs(2),
        ..Options::default()
    }
}

fn tabula(serial: u64, name: &str, refs: &[(u64, Option<u64>)], fill: u8) -> Record {
    let mut r = Record::new(Serial(serial), "test", name);
    r.data.push(DataEntry {
        name: format!("{name}.bin"),
        kind: DataKind::Other,
        bytes: vec![fill; 1000],
    });
    r.references = refs
        .iter()
        .map(|&(s, pinned)| Reference {
            serial: Serial(s),
            pinned,
        })
        .collect();
    r
}

/// The server side's store file.
#[derive(Debug)]
pub struct World {
    _dir: tempfile::TempDir,
    pub path: PathBuf,
}

impl World {
    /// - 10 wheel, v1 and v2; 20 car → wheel (latest); 21 truck → wheel v1 (pinned);
    ///   1 world → car, truck, car v1 (pinned);
    /// - 30 → 404, which does not exist;
    /// - 40 → 41 → 42 → 40 and 40 v1 (pinned); 41 → 41 itself;
    /// - 50 → 51 ..= 50 + FAN.
    pub fn build() -> World {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("server.redb");
        let store = Store::open(&path).expect("open");
        let mut records = vec![
            tabula(10, "Wheel", &[], 1),
            tabula(20, "Car", &[(10, None)], 2),
            tabula(21, "Truck", &[(10, Some(1))], 3),
            tabula(1, "World", &[(20, None), (21, None), (20, Some(1))], 4),
            tabula(30, "Dangling", &[(404, None)], 5),
            tabula(40, "A", &[(41, None)], 6),
            tabula(41, "B", &[(42, None), (41, None)], 7),
            tabula(42, "C", &[(40, None), (40, Some(1))], 8),
        ];
        let leaves: Vec<(u64, Option<u64>)> = (51..=50 + FAN).map(|s| (s, None)).collect();
        records.push(tabula(50, "Fan", &leaves, 9));
        records.extend((51..=50 + FAN).map(|s| tabula(s, "Leaf", &[], s as u8)));
        store.put_many(&records).expect("put");
        let wheel2 = tabula(10, "Wheel", &[], 11);
        assert_eq!(store.put(&wheel2).expect("v2").version, 2);
        World { _dir: dir, path }
    }

    pub fn open(&self) -> Store {
        Store::open_read_only(&self.path).expect("open world")
    }

    /// Damages a stored record's body (its CRC no longer matches) through redb directly.
    pub fn corrupt(&self, serial: Serial, version: u64) {
        let table: redb::TableDefinition<'_, (u64, u64), &[u8]> =
            redb::TableDefinition::new("records");
        let db = redb::Database::create(&self.path).expect("open redb");
        let txn = db.begin_write().expect("write");
        {
            let mut t = txn.open_table(table).expect("table");
            let mut bytes = t
                .get((serial.0, version))
                .expect("get")
                .expect("present")
                .value()
                .to_vec();
            let last = bytes.len() - 1;
            bytes[last] ^= 0xff;
            t.insert((serial.0, version), bytes.as_slice())
                .expect("insert");
        }
        txn.commit().expect("commit");
    }
}

/// The real server over the world.
pub fn serve(world: &World) -> RunningServer {
    tabularium::remote::spawn(world.open(), "127.0.0.1:0").expect("serve")
}

/// How a misbehaving server misbehaves.
#[derive(Debug, Clone, Copy)]
pub enum Mode {
    /// Flips one body byte of this serial's records, keeping the original SHA-256 header.
    FlipByteOf(u64),
    /// Answers a request for `asked` with `sent`'s record (right hash, wrong record).
    ServeInstead { asked: u64, sent: u64 },
    /// Answers `503` to the first N requests of each URL.
    FailFirst(u32),
    /// Sleeps this long in every request, counting requests in flight.
    Slow(Duration),
}

#[derive(Debug)]
pub struct BadState {
    store: Store,
    mode: Mode,
    seen: Mutex<HashMap<String, u32>>,
    pub requests: AtomicUsize,
    in_flight: AtomicUsize,
    pub max_in_flight: AtomicUsize,
}

#[derive(Debug)]
pub struct Bad {
    pub server: RunningServer,
    pub state: Arc<BadState>,
}

pub fn misbehaving(world: &World, mode: Mode) -> Bad {
    let state = Arc::new(BadState {
        store: world.open(),
        mode,
        seen: Mutex::new(HashMap::new()),
        requests: AtomicUsize::new(0),
        in_flight: AtomicUsize::new(0),
        max_in_flight: AtomicUsize::new(0),
    });
    let app = Router::new()
        .route("/v1/records/{serial}/{want}", get(bad_record))
        .route("/v1/batch", axum::routing::post(bad_batch))
        .with_state(state.clone());
    let server = server::spawn_router(app, "127.0.0.1:0").expect("serve");
    Bad { server, state }
}

/// `POST /v1/batch` (format 2, `tabularium::remote` batch): the records asked for, with
/// `FlipByteOf` one byte of that serial's flipped after its CRC-32 was taken; in every other mode
/// a `404`, so that clients fetch record by record.
async fn bad_batch(State(st): State<Arc<BadState>>, body: axum::body::Bytes) -> Response {
    st.requests.fetch_add(1, Ordering::SeqCst);
    let Mode::FlipByteOf(flip) = st.mode else {
        return StatusCode::NOT_FOUND.into_response();
    };
    let asked: serde_json::Value = serde_json::from_slice(&body).expect("a batch request");
    let items = asked["records"].as_array().expect("records").clone();
    let snap = st.store.snapshot().expect("snapshot");
    let mut out = b"TABB".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(items.len() as u32).to_le_bytes());
    for item in items {
        let serial = item["serial"].as_u64().expect("serial");
        let pin = item["version"].as_u64();
        out.extend_from_slice(&serial.to_le_bytes());
        out.extend_from_slice(&pin.unwrap_or(0).to_le_bytes());
        let v = pin.or_else(|| snap.latest_version(Serial(serial)).expect("latest"));
        let bytes = v.and_then(|v| {
            snap.get_bytes(Serial(serial), Version::Exact(v))
                .expect("get")
                .map(|b| (v, b))
        });
        let Some((v, mut bytes)) = bytes else {
            out.push(0);
            continue;
        };
        out.push(1);
        out.extend_from_slice(&v.to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&bytes).to_le_bytes());
        if serial == flip {
            let last = bytes.len() - 1;
            bytes[last] ^= 0x55;
        }
        out.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
        out.extend_from_slice(&bytes);
    }
    ([("content-type", "application/x-tabula-batch")], out).into_response()
}

async fn bad_record(
    State(st): State<Arc<BadState>>,
    Path((serial, want)): Path<(u64, String)>,
) -> Response {
    st.requests.fetch_add(1, Ordering::SeqCst);
    let key = format!("{serial}/{want}");
    let n = {
        let mut seen = st.seen.lock().expect("lock");
        let n = seen.entry(key).or_default();
        *n = n.saturating_add(1);
        *n
    };
    let version = if want == "latest" {
        Version::Latest
    } else {
        match want.parse() {
            Ok(v) => Version::Exact(v),
            Err(_) => return StatusCode::BAD_REQUEST.into_response(),
        }
    };
    match st.mode {
        Mode::FailFirst(k) if n <= k => {
            return (StatusCode::SERVICE_UNAVAILABLE, "try later").into_response();
        }
        Mode::Slow(d) => {
            let now = st.in_flight.fetch_add(1, Ordering::SeqCst) + 1;
            st.max_in_flight.fetch_max(now, Ordering::SeqCst);
            tokio::time::sleep(d).await;
            st.in_flight.fetch_sub(1, Ordering::SeqCst);
        }
        _ => {}
    }
    let source = match st.mode {
        Mode::ServeInstead { asked, sent } if asked == serial => sent,
        _ => serial,
    };
    let snap = st.store.snapshot().expect("snapshot");
    let Some(v) = (match version {
        Version::Exact(v) => Some(v),
        Version::Latest => snap.latest_version(Serial(source)).expect("latest"),
    }) else {
        return StatusCode::NOT_FOUND.into_response();
    };
    let Some(mut bytes) = snap
        .get_bytes(Serial(source), Version::Exact(v))
        .expect("get")
    else {
        return StatusCode::NOT_FOUND.into_response();
    };
    let sha = sha256_hex(&bytes);
    if let Mode::FlipByteOf(s) = st.mode
        && s == serial
    {
        let last = bytes.len() - 1;
        bytes[last] ^= 0x55;
    }
    (
        [
            ("x-tabula-sha256", sha),
            ("x-tabula-version", v.to_string()),
        ],
        bytes,
    )
        .into_response()
}
