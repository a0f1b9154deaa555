//! Records over HTTP: one record by its `GET`, with bounded retries and backoff, or many by one
//! batch `POST` ([`super::batch`]); then the checks of each — the SHA-256 (a single record's) or the
//! CRC-32 (a batch entry's) the server sent against the bytes, the decoding, and that the record
//! is the one asked for.

use std::time::Duration;

use sha2::{Digest, Sha256};

use super::batch::{self, BatchItem};
use super::error::RemoteError;
use super::{HEADER_SHA256, HEADER_VERSION, hex};
use crate::record::Record;
use crate::serial::Serial;
use crate::store::Version;

/// A record wanted: a serial and a version, `None` for the latest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) struct Want {
    pub serial: Serial,
    pub pin: Option<u64>,
}

impl Want {
    pub fn version(self) -> Version {
        self.pin.map_or(Version::Latest, Version::Exact)
    }

    pub fn url(self, base: &str) -> String {
        match self.pin {
            None => format!("{base}/v1/records/{}/latest", self.serial.0),
            Some(v) => format!("{base}/v1/records/{}/{v}", self.serial.0),
        }
    }
}

/// How hard to try.
#[derive(Debug, Clone, Copy)]
pub(super) struct Policy {
    pub attempts: u32,
    pub backoff: Duration,
    pub max_backoff: Duration,
    pub max_bytes: u64,
}

/// A verified record.
#[derive(Debug)]
pub(super) struct Fetched {
    pub want: Want,
    pub record: Record,
    pub len: usize,
    pub retries: u32,
}

/// Why one attempt failed: worth another try (connection trouble, 5xx), or final.
enum Failure {
    Retry(String),
    Fatal(RemoteError),
}

/// Fetches and verifies one record, retrying connection errors, timeouts and 5xx answers up to
/// `policy.attempts` times in all, sleeping `backoff`, then twice that, ... up to `max_backoff`.
pub(super) async fn fetch(
    http: reqwest::Client,
    base: std::sync::Arc<str>,
    want: Want,
    policy: Policy,
) -> Result<Fetched, RemoteError> {
    let url = want.url(&base);
    let mut delay = policy.backoff;
    let mut attempt = 1;
    loop {
        match attempt_once(&http, &url, want, policy.max_bytes).await {
            Ok((bytes, sha, header_version)) => {
                let record = verify(&url, want, &bytes, Check::Sha256(&sha), header_version)?;
                return Ok(Fetched {
                    want,
                    record,
                    len: bytes.len(),
                    retries: attempt - 1,
                });
            }
            Err(Failure::Fatal(e)) => return Err(e),
            Err(Failure::Retry(last)) if attempt >= policy.attempts.max(1) => {
                return Err(RemoteError::Unreachable {
                    serial: want.serial,
                    version: want.version(),
                    url,
                    attempts: attempt,
                    last,
                });
            }
            Err(Failure::Retry(_)) => {
                tokio::time::sleep(delay).await;
                delay = (delay * 2).min(policy.max_backoff);
                attempt += 1;
            }
        }
    }
}

/// What a batch request gave.
pub(super) enum BatchOutcome {
    /// Every record asked for, verified.
    Records(Vec<Fetched>),
    /// The batch could not be had (the route is unknown — an older server, a cache in between that
    /// only passes `GET`s — or the server or the way to it failed): fetch these one by one, which
    /// has its own retries and is what a reverse cache can serve.
    Fallback(Vec<Want>),
}

/// Fetches `wants` in one batch request and verifies every record as [`fetch`] does. A record the
/// server does not have is [`RemoteError::NotFound`]; an answer that does not parse, or holds
/// another record than the one asked for, is an error naming the batch URL.
pub(super) async fn fetch_batch(
    http: reqwest::Client,
    base: std::sync::Arc<str>,
    wants: Vec<Want>,
    policy: Policy,
) -> Result<BatchOutcome, RemoteError> {
    let url = format!("{base}/v1/batch");
    let items: Vec<BatchItem> = wants
        .iter()
        .map(|w| BatchItem {
            serial: w.serial,
            pin: w.pin,
        })
        .collect();
    let answer = http
        .post(&url)
        .header(reqwest::header::CONTENT_TYPE, "application/json")
        .body(batch::request_body(&items))
        .send()
        .await;
    let Ok(mut resp) = answer else {
        return Ok(BatchOutcome::Fallback(wants));
    };
    let is_batch = resp
        .headers()
        .get(reqwest::header::CONTENT_TYPE)
        .is_some_and(|v| v.as_bytes() == batch::CONTENT_TYPE.as_bytes());
    if !resp.status().is_success() || !is_batch {
        return Ok(BatchOutcome::Fallback(wants));
    }
    // At most the record limit per item, plus the framing.
    let limit = policy
        .max_bytes
        .saturating_add(64)
        .saturating_mul(wants.len() as u64)
        .saturating_add(16);
    let bad = |reason: String| RemoteError::BadBatch {
        url: url.clone(),
        records: wants.len(),
        reason,
    };
    if resp.content_length().is_some_and(|n| n > limit) {
        return Err(bad(format!("it announces more than {limit} bytes")));
    }
    let mut body = Vec::new();
    loop {
        match resp.chunk().await {
            Ok(Some(chunk)) => body.extend_from_slice(&chunk),
            Ok(None) => break,
            Err(_) => return Ok(BatchOutcome::Fallback(wants)),
        }
        if body.len() as u64 > limit {
            return Err(bad(format!("it is longer than {limit} bytes")));
        }
    }
    let entries = batch::read_answer(&body, wants.len()).map_err(bad)?;
    let mut out = Vec::with_capacity(wants.len());
    for (&want, entry) in wants.iter().zip(entries) {
        if entry.serial != want.serial || entry.pin != want.pin {
            return Err(bad(format!(
                "an entry answers {} ({:?}) where {} ({:?}) was asked",
                entry.serial, entry.pin, want.serial, want.pin
            )));
        }
        let Some((version, crc, bytes)) = entry.found else {
            return Err(RemoteError::NotFound {
                serial: want.serial,
                version: want.version(),
                url: url.clone(),
            });
        };
        if bytes.len() as u64 > policy.max_bytes {
            return Err(RemoteError::TooLarge {
                serial: want.serial,
                version: want.version(),
                url: url.clone(),
                limit: policy.max_bytes,
            });
        }
        let record = verify(&url, want, bytes, Check::Crc32(crc), version)?;
        out.push(Fetched {
            want,
            record,
            len: bytes.len(),
            retries: 0,
        });
    }
    Ok(BatchOutcome::Records(out))
}

/// One GET: the body, the SHA-256 header and the version header.
async fn attempt_once(
    http: &reqwest::Client,
    url: &str,
    want: Want,
    max_bytes: u64,
) -> Result<(Vec<u8>, String, u64), Failure> {
    let (serial, version) = (want.serial, want.version());
    let mut resp = http
        .get(url)
        .send()
        .await
        .map_err(|e| Failure::Retry(chain(&e)))?;
    let status = resp.status();
    if status == reqwest::StatusCode::NOT_FOUND {
        return Err(Failure::Fatal(RemoteError::NotFound {
            serial,
            version,
            url: url.to_string(),
        }));
    }
    if status.is_server_error() || status == reqwest::StatusCode::TOO_MANY_REQUESTS {
        return Err(Failure::Retry(format!("HTTP status {}", status.as_u16())));
    }
    if !status.is_success() {
        let body = resp.text().await.unwrap_or_default();
        return Err(Failure::Fatal(RemoteError::Status {
            serial,
            version,
            url: url.to_string(),
            status: status.as_u16(),
            body: body.trim().chars().take(200).collect(),
        }));
    }
    let bad_header = |header| {
        Failure::Fatal(RemoteError::BadHeader {
            serial,
            version,
            url: url.to_string(),
            header,
        })
    };
    let header = |name| {
        resp.headers()
            .get(name)
            .and_then(|v| v.to_str().ok())
            .map(str::to_string)
    };
    let sha = header(HEADER_SHA256)
        .filter(|s| s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit()))
        .ok_or_else(|| bad_header(HEADER_SHA256))?;
    let header_version = header(HEADER_VERSION)
        .and_then(|v| v.parse::<u64>().ok())
        .ok_or_else(|| bad_header(HEADER_VERSION))?;
    let too_large = || {
        Failure::Fatal(RemoteError::TooLarge {
            serial,
            version,
            url: url.to_string(),
            limit: max_bytes,
        })
    };
    if resp.content_length().is_some_and(|n| n > max_bytes) {
        return Err(too_large());
    }
    let mut bytes = Vec::with_capacity(
        resp.content_length()
            .map_or(0, |n| usize::try_from(n).unwrap_or(0)),
    );
    while let Some(chunk) = resp.chunk().await.map_err(|e| Failure::Retry(chain(&e)))? {
        bytes.extend_from_slice(&chunk);
        if bytes.len() as u64 > max_bytes {
            return Err(too_large());
        }
    }
    Ok((bytes, sha, header_version))
}

/// What a received record's bytes are checked against: a single record's SHA-256 (hex, from
/// `x-tabula-sha256`), or a batch entry's CRC-32 ([`batch`]).
#[derive(Debug, Clone, Copy)]
enum Check<'a> {
    Sha256(&'a str),
    Crc32(u32),
}

/// The checks of a received record; see the module doc.
fn verify(
    url: &str,
    want: Want,
    bytes: &[u8],
    check: Check<'_>,
    header_version: u64,
) -> Result<Record, RemoteError> {
    let (serial, version) = (want.serial, want.version());
    let (name, expected, actual) = match check {
        Check::Sha256(sha) => (
            "sha256",
            sha.to_ascii_lowercase(),
            hex(&Sha256::digest(bytes)),
        ),
        Check::Crc32(crc) => (
            "crc32",
            format!("{crc:08x}"),
            format!("{:08x}", crc32fast::hash(bytes)),
        ),
    };
    if actual != expected {
        return Err(RemoteError::HashMismatch {
            serial,
            version,
            url: url.to_string(),
            check: name,
            expected,
            actual,
            len: bytes.len(),
        });
    }
    let record = Record::decode(bytes).map_err(|source| RemoteError::Decode {
        serial,
        version,
        url: url.to_string(),
        source,
    })?;
    let right = record.serial == serial
        && record.version == header_version
        && record.version != 0
        && want.pin.is_none_or(|p| p == record.version);
    if !right {
        return Err(RemoteError::WrongRecord {
            serial,
            version,
            url: url.to_string(),
            found_serial: record.serial,
            found_version: record.version,
            header_version,
        });
    }
    Ok(record)
}

/// An error with its causes, `: `-separated (reqwest's own message omits them).
fn chain(e: &dyn std::error::Error) -> String {
    let mut out = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        out.push_str(": ");
        out.push_str(&c.to_string());
        cause = c.source();
    }
    out
}
