//! The errors of the Primum Tabularium client ([`RemoteError`]) and server ([`ServeError`]).
//!
//! Every client error about one record names the tabula (serial and the version asked for) and the
//! URL it was fetched from, so a message alone says which request failed and where.

use std::net::SocketAddr;

use crate::record::DecodeError;
use crate::serial::Serial;
use crate::store::{StoreError, Version};

/// A failure of [`Client::ensure`](super::Client::ensure). Nothing fetched is stored when it fails.
#[derive(Debug, thiserror::Error)]
pub enum RemoteError {
    #[error("`{url}` is not a usable Primum Tabularium URL: {reason}")]
    BadUrl { url: String, reason: String },
    #[error("cannot set up the HTTP client: {0}")]
    Setup(String),
    #[error("the legion list of {url}: {reason}")]
    Listing { url: String, reason: String },
    #[error("tabula {serial} ({version}) does not exist on {url}")]
    NotFound {
        serial: Serial,
        version: Version,
        url: String,
    },
    #[error("tabula {serial} ({version}) from {url}: HTTP status {status}: {body}")]
    Status {
        serial: Serial,
        version: Version,
        url: String,
        status: u16,
        body: String,
    },
    #[error("tabula {serial} ({version}) from {url}: gave up after {attempts} attempt(s): {last}")]
    Unreachable {
        serial: Serial,
        version: Version,
        url: String,
        attempts: u32,
        last: String,
    },
    #[error("tabula {serial} ({version}) from {url}: header `{header}` is missing or invalid")]
    BadHeader {
        serial: Serial,
        version: Version,
        url: String,
        header: &'static str,
    },
    #[error(
        "tabula {serial} ({version}) from {url}: {check} mismatch: the server says {expected}, \
         the {len} bytes received hash to {actual}"
    )]
    HashMismatch {
        serial: Serial,
        version: Version,
        url: String,
        /// `sha256` (a single record's `x-tabula-sha256`) or `crc32` (a batch entry's).
        check: &'static str,
        expected: String,
        actual: String,
        len: usize,
    },
    #[error(
        "tabula {serial} ({version}) from {url}: the record is larger than the {limit}-byte limit"
    )]
    TooLarge {
        serial: Serial,
        version: Version,
        url: String,
        limit: u64,
    },
    #[error("tabula {serial} ({version}) from {url}: the record does not decode: {source}")]
    Decode {
        serial: Serial,
        version: Version,
        url: String,
        source: DecodeError,
    },
    #[error(
        "tabula {serial} ({version}) from {url}: the server sent {found_serial} v{found_version} \
         (header says v{header_version})"
    )]
    WrongRecord {
        serial: Serial,
        version: Version,
        url: String,
        found_serial: Serial,
        found_version: u64,
        header_version: u64,
    },
    #[error("the batch of {records} record(s) from {url} is malformed: {reason}")]
    BadBatch {
        url: String,
        records: usize,
        reason: String,
    },
    #[error("storing the fetched tabulae: {0}")]
    Store(#[from] StoreError),
    #[error("a fetch task failed: {0}")]
    Task(String),
}

/// A failure to start or run the Primum Tabularium server.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: String,
        source: std::io::Error,
    },
    #[error("cannot start the server's runtime: {0}")]
    Runtime(std::io::Error),
    #[error("the server on {addr} failed: {source}")]
    Serve {
        addr: SocketAddr,
        source: std::io::Error,
    },
    #[error("the server thread on {0} panicked")]
    Panicked(SocketAddr),
}
