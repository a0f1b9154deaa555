//! The Primum Tabularium (seed T4): the central store that serves tabula records over HTTP, and the
//! client that fetches what a local store lacks.
//!
//! # The protocol, version 1
//!
//! Plain HTTP/1.1 `GET`s; a serial in a URL is its decimal number.
//!
//! | route | answer |
//! | --- | --- |
//! | `/v1/records/{serial}/latest` | the latest version's record |
//! | `/v1/records/{serial}/{version}` | that version's record |
//! | `/v1/records/{serial}/versions` | JSON `{"serial": n, "latest": n, "versions": [n, ...]}` |
//! | `/v1/legions` | JSON `{"legions": {"name": [serial, ...], ...}}`: every legion and its tabulae |
//! | `POST /v1/batch` | many records in one answer (format in `batch.rs`; never cached) |
//!
//! A record answer is `200` with the record's bytes exactly as stored (format in [`crate::record`]),
//! `content-type: application/octet-stream` and the headers `x-tabula-serial`, `x-tabula-version`
//! (decimal) and `x-tabula-sha256` (lowercase hex SHA-256 of the body). A tabula or version that is not
//! there is `404`; a malformed serial or version `400`; a store failure `500`. Error bodies are one
//! line of text.
//!
//! **Caching.** Records are immutable per version, so any standard HTTP cache can serve them: a
//! record answer carries a strong `ETag` (its SHA-256 in quotes) and, at an exact version,
//! `cache-control: public, max-age=31536000, immutable`; the latest record of a serial changes when
//! a new version is stored, so it gets `public, max-age=5, stale-if-error=604800` (a cache may serve
//! it while this server is down). The listings carry an `ETag` of their body and `no-cache`. A
//! request whose `If-None-Match` names the current tag is answered `304 Not Modified` without a
//! body. `tabularium/tests/remote_cache.rs` puts a real nginx cache in front of the server.
//!
//! # The client
//!
//! ```no_run
//! use tabularium::remote::Client;
//! use tabularium::{Serial, Store, Version};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let store = Store::open(std::path::Path::new("tabularium.redb"))?;
//! let client = Client::new("http://127.0.0.1:7410", &store)?;
//! let report = client.ensure(Serial(42), Version::Latest)?;
//! println!("{} fetched, {} cached", report.fetched.len(), report.cached);
//! // Now `store.get(Serial(42), Version::Latest)` and everything it references resolve locally.
//! # Ok(())
//! # }
//! ```
//!
//! [`Client::ensure`] is what a runtime calls before playing a world whose tabulae may be missing: it
//! fetches the tabula and, transitively, every [`Reference`](crate::record::Reference) of every record
//! it reaches — a pinned reference that version, an unpinned one the latest — and returns a
//! [`FetchReport`]. It is cache-first: what the local store already holds is used without asking the
//! server, so a cached world plays offline. Each record is checked before it is kept: the body must
//! hash to `x-tabula-sha256`, decode, and be the serial and version asked for; connection errors,
//! timeouts and `5xx` answers are retried a bounded number of times with doubling backoff; independent
//! records are fetched concurrently (bounded, [`Options::concurrency`]); cycles end (visited set). The
//! whole closure is stored in one transaction, or, on any error, nothing is. Errors are
//! [`RemoteError`]s naming the serial, the version and the URL. The walk is described in [`client`].
//!
//! # The server
//!
//! [`server::spawn`] serves a [`Store`](crate::Store) on an address from its own thread and tokio
//! runtime and returns a [`RunningServer`] (its address; it stops when dropped); [`server::router`] is
//! the axum router, for embedding. `ultraport tabularium serve --db PATH --addr HOST:PORT` runs it.

mod batch;
pub mod client;
pub mod error;
mod fetch;
pub mod server;

pub use client::{Client, FetchReport, Options};
pub use error::{RemoteError, ServeError};
pub use server::{RunningServer, router, spawn};

/// The header with the lowercase hex SHA-256 of a record answer's body.
pub const HEADER_SHA256: &str = "x-tabula-sha256";
/// The header with the record's version, in decimal.
pub const HEADER_VERSION: &str = "x-tabula-version";
/// The header with the record's serial, in decimal.
pub const HEADER_SERIAL: &str = "x-tabula-serial";

/// Lowercase hex.
pub(crate) fn hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    bytes
        .iter()
        .fold(String::with_capacity(bytes.len() * 2), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}
