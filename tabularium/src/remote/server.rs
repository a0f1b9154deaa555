//! The Primum Tabularium server: a store's records over HTTP (axum on tokio).
//!
//! The routes are listed in the [module doc](super). Records are served exactly as stored — the server
//! does not decode them — with their SHA-256, so a client can tell bytes damaged on the way from a
//! record that was stored damaged (that one hashes right and fails to decode). Store reads run on
//! tokio's blocking pool, never on the async workers.

use std::net::SocketAddr;
use std::sync::Arc;

use axum::Router;
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use sha2::{Digest, Sha256};

use super::batch::{self, BatchItem};
use super::error::ServeError;
use super::{HEADER_SERIAL, HEADER_SHA256, HEADER_VERSION, hex};
use crate::serial::Serial;
use crate::store::{Store, StoreError, Version};

/// The router of the Primum Tabularium over `store` (for embedding in a larger axum app; [`spawn`]
/// serves it on its own).
pub fn router(store: Arc<Store>) -> Router {
    Router::new()
        .route("/v1/records/{serial}/latest", get(latest))
        .route("/v1/records/{serial}/versions", get(versions))
        .route("/v1/records/{serial}/{version}", get(exact))
        .route("/v1/legions", get(legions))
        .route(
            "/v1/batch",
            post(batch_records).layer(DefaultBodyLimit::max(batch::MAX_REQUEST_BYTES)),
        )
        .with_state(store)
}

/// `Cache-Control` of a record at an exact version: records are immutable per version, so any
/// cache may keep it for a year without asking again.
const IMMUTABLE: &str = "public, max-age=31536000, immutable";
/// `Cache-Control` of a serial's latest record: it changes when a new version is stored, so caches
/// keep it briefly, and may serve it stale for a week while this server cannot be reached.
const LATEST: &str = "public, max-age=5, stale-if-error=604800";
/// `Cache-Control` of the listings: revalidated (by their `ETag`) on every use.
const LISTING: &str = "no-cache";

async fn latest(
    State(store): State<Arc<Store>>,
    Path(serial): Path<String>,
    request: HeaderMap,
) -> Response {
    match parse_serial(&serial) {
        Ok(serial) => record(store, serial, Version::Latest, &request).await,
        Err(r) => r,
    }
}

async fn exact(
    State(store): State<Arc<Store>>,
    Path((serial, version)): Path<(String, String)>,
    request: HeaderMap,
) -> Response {
    let serial = match parse_serial(&serial) {
        Ok(s) => s,
        Err(r) => return r,
    };
    match version.parse::<u64>() {
        Ok(v) => record(store, serial, Version::Exact(v), &request).await,
        Err(_) => text(
            StatusCode::BAD_REQUEST,
            format!("`{version}` is not a version: a number, `latest` or `versions`"),
        ),
    }
}

async fn versions(
    State(store): State<Arc<Store>>,
    Path(serial): Path<String>,
    request: HeaderMap,
) -> Response {
    let serial = match parse_serial(&serial) {
        Ok(s) => s,
        Err(r) => return r,
    };
    let found = tokio::task::spawn_blocking(move || -> Result<_, StoreError> {
        let snap = store.snapshot()?;
        Ok((snap.versions(serial)?, snap.latest_version(serial)?))
    })
    .await;
    match found {
        Err(e) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Err(e)) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Ok((list, _))) if list.is_empty() => not_found(serial, Version::Latest),
        Ok(Ok((list, latest))) => json_listing(
            &serde_json::json!({
                "serial": serial.0,
                "latest": latest,
                "versions": list,
            }),
            &request,
        ),
    }
}

/// Every legion of the store with the serials of its tabulae (e.g. for a viewer's channel list:
/// channel `N` is legion `channel_N`).
async fn legions(State(store): State<Arc<Store>>, request: HeaderMap) -> Response {
    match tokio::task::spawn_blocking(move || store.legions()).await {
        Err(e) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Err(e)) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Ok(map)) => {
            let legions: serde_json::Map<String, serde_json::Value> = map
                .into_iter()
                .map(|(name, serials)| {
                    let serials: Vec<u64> = serials.iter().map(|s| s.0).collect();
                    (name, serde_json::json!(serials))
                })
                .collect();
            json_listing(&serde_json::json!({ "legions": legions }), &request)
        }
    }
}

/// A JSON listing with a strong `ETag` (the SHA-256 of its body) and [`LISTING`] caching; `304`
/// when the request's `If-None-Match` already names it.
fn json_listing(value: &serde_json::Value, request: &HeaderMap) -> Response {
    let body = value.to_string();
    let tag = format!("\"{}\"", hex(&Sha256::digest(body.as_bytes())));
    let mut headers = caching(&tag, LISTING);
    if not_modified(request, &tag) {
        return (StatusCode::NOT_MODIFIED, headers).into_response();
    }
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/json"),
    );
    (StatusCode::OK, headers, body).into_response()
}

/// The `ETag` and `Cache-Control` headers.
fn caching(tag: &str, control: &'static str) -> HeaderMap {
    let mut headers = HeaderMap::new();
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static(control));
    if let Ok(v) = HeaderValue::from_str(tag) {
        headers.insert(header::ETAG, v);
    }
    headers
}

/// Whether `If-None-Match` (RFC 9110 §13.1.2: `*` or a list of entity tags, compared weakly)
/// matches `tag`.
fn not_modified(request: &HeaderMap, tag: &str) -> bool {
    let bare = |t: &str| t.trim().trim_start_matches("W/").to_string();
    request
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .any(|t| t.trim() == "*" || bare(t) == bare(tag))
}

/// One record's bytes with its version and SHA-256 in the headers, its SHA-256 as a strong `ETag`,
/// cacheable for a year at an exact version and briefly as the latest; `304 Not Modified` without a
/// body when the request's `If-None-Match` names it.
async fn record(store: Arc<Store>, serial: Serial, want: Version, request: &HeaderMap) -> Response {
    let found = tokio::task::spawn_blocking(move || lookup(&store, serial, want)).await;
    let (version, bytes, sha) = match found {
        Err(e) => return text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Err(e)) => return text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Ok(None)) => return not_found(serial, want),
        Ok(Ok(Some(found))) => found,
    };
    let control = match want {
        Version::Exact(_) => IMMUTABLE,
        Version::Latest => LATEST,
    };
    let mut headers = caching(&format!("\"{sha}\""), control);
    headers.insert(HEADER_SERIAL, HeaderValue::from(serial.0));
    headers.insert(HEADER_VERSION, HeaderValue::from(version));
    if let Ok(v) = HeaderValue::from_str(&sha) {
        headers.insert(HEADER_SHA256, v);
    }
    if not_modified(request, &format!("\"{sha}\"")) {
        return (StatusCode::NOT_MODIFIED, headers).into_response();
    }
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/octet-stream"),
    );
    (StatusCode::OK, headers, bytes).into_response()
}

/// `POST /v1/batch`: many records in one answer (format in [`batch`]), read from one snapshot.
async fn batch_records(State(store): State<Arc<Store>>, body: Bytes) -> Response {
    let items = match batch::parse_request(&body) {
        Ok(items) => items,
        Err(reason) => return text(StatusCode::BAD_REQUEST, reason),
    };
    let found = tokio::task::spawn_blocking(move || -> Result<Vec<u8>, StoreError> {
        let snap = store.snapshot()?;
        let mut out = batch::Writer::new(items.len());
        for BatchItem { serial, pin } in items {
            let version = match pin {
                Some(v) => Some(v),
                None => snap.latest_version(serial)?,
            };
            let bytes = match version {
                Some(v) => snap.get_bytes(serial, Version::Exact(v))?.map(|b| (v, b)),
                None => None,
            };
            out.push(serial, pin, bytes.as_ref().map(|(v, b)| (*v, b.as_slice())));
        }
        Ok(out.finish())
    })
    .await;
    match found {
        Err(e) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Err(e)) => text(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()),
        Ok(Ok(body)) => {
            let mut headers = HeaderMap::new();
            headers.insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static(batch::CONTENT_TYPE),
            );
            headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
            (StatusCode::OK, headers, body).into_response()
        }
    }
}

/// The stored bytes of `serial` at `want`, with the version and the hex SHA-256.
fn lookup(
    store: &Store,
    serial: Serial,
    want: Version,
) -> Result<Option<(u64, Vec<u8>, String)>, StoreError> {
    let snap = store.snapshot()?;
    let version = match want {
        Version::Exact(v) => v,
        Version::Latest => match snap.latest_version(serial)? {
            Some(v) => v,
            None => return Ok(None),
        },
    };
    Ok(snap
        .get_bytes(serial, Version::Exact(version))?
        .map(|bytes| {
            let sha = hex(&Sha256::digest(&bytes));
            (version, bytes, sha)
        }))
}

/// A serial in a URL: its decimal number.
fn parse_serial(s: &str) -> Result<Serial, Response> {
    s.parse::<u64>().map(Serial).map_err(|_| {
        text(
            StatusCode::BAD_REQUEST,
            format!("`{s}` is not a serial (a decimal number)"),
        )
    })
}

fn not_found(serial: Serial, want: Version) -> Response {
    text(
        StatusCode::NOT_FOUND,
        format!("tabula {serial} ({want}) is not in this tabularium"),
    )
}

fn text(status: StatusCode, body: String) -> Response {
    (status, body + "\n").into_response()
}

/// A server running on its own thread and runtime; stopped (gracefully) when dropped.
#[derive(Debug)]
pub struct RunningServer {
    addr: SocketAddr,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<Result<(), ServeError>>>,
}

impl RunningServer {
    /// The address it listens on (the real port when bound to port 0).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// `http://ADDR`, the URL to give a [`Client`](super::Client).
    pub fn url(&self) -> String {
        format!("http://{}", self.addr)
    }

    /// Blocks until the server fails (it does not stop by itself).
    pub fn wait(mut self) -> Result<(), ServeError> {
        let keep = self.stop.take();
        let result = self.join();
        drop(keep);
        result
    }

    /// Stops accepting, lets requests in flight finish, and waits for the thread.
    pub fn stop(mut self) -> Result<(), ServeError> {
        self.shutdown()
    }

    fn shutdown(&mut self) -> Result<(), ServeError> {
        if let Some(stop) = self.stop.take() {
            // The receiver is gone only when the server already ended; `join` reports how.
            let _ = stop.send(());
        }
        self.join()
    }

    fn join(&mut self) -> Result<(), ServeError> {
        match self.thread.take() {
            None => Ok(()),
            Some(t) => t.join().map_err(|_| ServeError::Panicked(self.addr))?,
        }
    }
}

impl Drop for RunningServer {
    fn drop(&mut self) {
        let _ = self.shutdown();
    }
}

/// Serves `store` on `addr` (e.g. `127.0.0.1:0`) from a new thread; returns once it is listening.
pub fn spawn(store: Store, addr: &str) -> Result<RunningServer, ServeError> {
    spawn_router(router(Arc::new(store)), addr)
}

/// Serves any axum `app` on `addr` the way [`spawn`] serves a store (tests use it for servers that
/// misbehave on purpose).
pub fn spawn_router(app: Router, addr: &str) -> Result<RunningServer, ServeError> {
    let bind = |source| ServeError::Bind {
        addr: addr.to_string(),
        source,
    };
    let listener = std::net::TcpListener::bind(addr).map_err(bind)?;
    listener.set_nonblocking(true).map_err(bind)?;
    let local = listener.local_addr().map_err(bind)?;
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(workers)
        .thread_name("tabularium-serve")
        .enable_all()
        .build()
        .map_err(ServeError::Runtime)?;
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let thread = std::thread::Builder::new()
        .name(format!("tabularium-serve {local}"))
        .spawn(move || {
            rt.block_on(async move {
                let listener = tokio::net::TcpListener::from_std(listener)?;
                axum::serve(listener, app)
                    .with_graceful_shutdown(async {
                        let _ = stopped.await;
                    })
                    .await
            })
            .map_err(|source| ServeError::Serve {
                addr: local,
                source,
            })
        })
        .map_err(ServeError::Runtime)?;
    Ok(RunningServer {
        addr: local,
        stop: Some(stop),
        thread: Some(thread),
    })
}
