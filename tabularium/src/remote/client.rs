//! The Primum Tabularium client: fetch a tabula and everything it references into the local store.
//!
//! [`Client::ensure`] walks the reference graph from one tabula. Each wanted `(serial, version)` is
//! looked up in the local store first (through one snapshot); what is there is used as it is and only
//! its references are followed, so a closure that is already cached needs no network at all. What is
//! missing is fetched, up to [`Options::concurrency`] requests at a time — in batches of up to
//! [`Options::batch`] records when more than one is known to be missing, otherwise by the record's
//! own `GET` — and its references join the walk as soon as it arrives. A visited set of wanted `(serial, pin)` pairs makes every cycle end.
//! When the walk is complete, every fetched record is stored in one transaction
//! ([`Store::put_exact`], keeping the server's versions); when any fetch fails, nothing is stored.

use std::collections::{BTreeMap, HashSet, VecDeque};
use std::sync::Arc;
use std::time::Duration;

use tokio::task::JoinSet;

use super::error::RemoteError;
use super::fetch::{BatchOutcome, Fetched, Policy, Want, fetch, fetch_batch};
use crate::record::Record;
use crate::serial::Serial;
use crate::store::{Snapshot, Store, Version};

/// How a [`Client`] fetches.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Requests in flight at once (at least 1).
    pub concurrency: usize,
    /// Tries per record, the first included, on connection errors, timeouts and 5xx answers.
    pub attempts: u32,
    /// The sleep before the first retry; it doubles for each further retry.
    pub backoff: Duration,
    /// The longest sleep between two tries.
    pub max_backoff: Duration,
    /// How long one request may take, connection and body included.
    pub timeout: Duration,
    /// How long connecting may take.
    pub connect_timeout: Duration,
    /// The largest record accepted, in bytes.
    pub max_record_bytes: u64,
    /// The most records asked for in one batch request (`POST /v1/batch`); 0 or 1 fetches every
    /// record by its own `GET`, the requests a reverse cache can serve. When a batch cannot be had
    /// (an older server, a cache that only passes `GET`s, a failing server), the walk goes on one
    /// record at a time.
    pub batch: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            concurrency: 8,
            attempts: 4,
            backoff: Duration::from_millis(100),
            max_backoff: Duration::from_secs(2),
            timeout: Duration::from_secs(60),
            connect_timeout: Duration::from_secs(10),
            max_record_bytes: 1 << 30,
            batch: 256,
        }
    }
}

/// What [`Client::ensure`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FetchReport {
    /// The tabula asked for, with the version it resolved to.
    pub root: (Serial, u64),
    /// The records fetched and stored, ascending by serial and version.
    pub fetched: Vec<(Serial, u64)>,
    /// How many records (distinct serial and version) of the closure were already in the local store.
    pub cached: usize,
    /// Bytes of the records fetched.
    pub bytes: u64,
    /// Requests that were tried again.
    pub retries: u32,
    /// Requests made: batches and single records.
    pub requests: u32,
    /// The time spent storing what was fetched (the one durable transaction).
    pub store_time: Duration,
}

/// A client of one Primum Tabularium, filling one local store.
#[derive(Debug)]
pub struct Client<'s> {
    base: Arc<str>,
    store: &'s Store,
    http: reqwest::Client,
    runtime: tokio::runtime::Runtime,
    options: Options,
}

impl<'s> Client<'s> {
    /// A client of the server at `url` (`http://host:port`, or `https://`, with an optional path
    /// prefix) with the default [`Options`].
    pub fn new(url: &str, store: &'s Store) -> Result<Client<'s>, RemoteError> {
        Client::with_options(url, store, Options::default())
    }

    pub fn with_options(
        url: &str,
        store: &'s Store,
        options: Options,
    ) -> Result<Client<'s>, RemoteError> {
        let bad = |reason: String| RemoteError::BadUrl {
            url: url.to_string(),
            reason,
        };
        let parsed = reqwest::Url::parse(url).map_err(|e| bad(e.to_string()))?;
        if !matches!(parsed.scheme(), "http" | "https") {
            return Err(bad(format!(
                "the scheme is `{}`, not http or https",
                parsed.scheme()
            )));
        }
        if parsed.query().is_some() || parsed.fragment().is_some() {
            return Err(bad("it has a query or a fragment".into()));
        }
        let concurrency = options.concurrency.max(1);
        let http = reqwest::Client::builder()
            .user_agent(concat!("ultraport-tabularium/", env!("CARGO_PKG_VERSION")))
            .timeout(options.timeout)
            .connect_timeout(options.connect_timeout)
            .pool_max_idle_per_host(concurrency)
            .build()
            .map_err(|e| RemoteError::Setup(e.to_string()))?;
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|e| RemoteError::Setup(e.to_string()))?;
        Ok(Client {
            base: Arc::from(url.trim_end_matches('/')),
            store,
            http,
            runtime,
            options: Options {
                concurrency,
                ..options
            },
        })
    }

    /// The server's URL, without a trailing `/`.
    pub fn url(&self) -> &str {
        &self.base
    }

    /// Every legion the server holds, with the serials of its tabulae (`/v1/legions`).
    pub fn legions(&self) -> Result<BTreeMap<String, Vec<Serial>>, RemoteError> {
        let url = format!("{}/v1/legions", self.base);
        let fail = |reason: String| RemoteError::Listing {
            url: url.clone(),
            reason,
        };
        let body: serde_json::Value = self.runtime.block_on(async {
            let answer = self
                .http
                .get(&url)
                .send()
                .await
                .map_err(|e| fail(e.to_string()))?;
            let status = answer.status();
            if !status.is_success() {
                let text = answer.text().await.unwrap_or_default();
                return Err(fail(format!("HTTP status {status}: {text}")));
            }
            let bytes = answer.bytes().await.map_err(|e| fail(e.to_string()))?;
            serde_json::from_slice(&bytes).map_err(|e| fail(e.to_string()))
        })?;
        let Some(map) = body.get("legions").and_then(|l| l.as_object()) else {
            return Err(fail("the answer has no `legions` object".into()));
        };
        map.iter()
            .map(|(name, serials)| {
                let serials = serials
                    .as_array()
                    .and_then(|a| a.iter().map(|s| s.as_u64().map(Serial)).collect())
                    .ok_or_else(|| fail(format!("legion `{name}`: serials are not numbers")))?;
                Ok((name.clone(), serials))
            })
            .collect()
    }

    /// Makes `serial` at `version` and its whole reference closure present in the local store,
    /// fetching what is missing (see the module doc). Blocking: from async code, call it on a blocking
    /// thread (`spawn_blocking`), not on a runtime's worker.
    pub fn ensure(&self, serial: Serial, version: Version) -> Result<FetchReport, RemoteError> {
        let root = Want {
            serial,
            pin: match version {
                Version::Latest => None,
                Version::Exact(v) => Some(v),
            },
        };
        let (mut report, records) = self.runtime.block_on(self.walk(root))?;
        if !records.is_empty() {
            let t = std::time::Instant::now();
            self.store.put_exact(&records)?;
            report.store_time = t.elapsed();
        }
        Ok(report)
    }

    /// The walk; returns the report and the records to store.
    async fn walk(&self, root: Want) -> Result<(FetchReport, Vec<Record>), RemoteError> {
        let snap = self.store.snapshot()?;
        let policy = Policy {
            attempts: self.options.attempts,
            backoff: self.options.backoff,
            max_backoff: self.options.max_backoff,
            max_bytes: self.options.max_record_bytes,
        };
        let mut report = FetchReport {
            root: (root.serial, 0),
            fetched: Vec::new(),
            cached: 0,
            bytes: 0,
            retries: 0,
            requests: 0,
            store_time: Duration::ZERO,
        };
        let mut cached: HashSet<(u64, u64)> = HashSet::new();
        let mut seen: HashSet<Want> = HashSet::new();
        let mut queue: VecDeque<Want> = VecDeque::from([root]);
        let mut pending: VecDeque<Want> = VecDeque::new();
        let mut fetched: BTreeMap<(u64, u64), Record> = BTreeMap::new();
        let mut root_version = None;
        let mut tasks: JoinSet<Result<BatchOutcome, RemoteError>> = JoinSet::new();
        let mut batch = self.options.batch;
        loop {
            while let Some(want) = queue.pop_front() {
                if !seen.insert(want) {
                    continue;
                }
                // A pin of a version this walk already fetched (as some serial's latest).
                if let Some(v) = want.pin
                    && let Some(r) = fetched.get(&(want.serial.0, v))
                {
                    queue.extend(wants(r));
                    continue;
                }
                match local(&snap, want)? {
                    Some(r) => {
                        cached.insert((r.serial.0, r.version));
                        if want == root {
                            root_version = Some(r.version);
                        }
                        queue.extend(wants(&r));
                    }
                    None => pending.push_back(want),
                }
            }
            while tasks.len() < self.options.concurrency && !pending.is_empty() {
                let (http, base) = (self.http.clone(), self.base.clone());
                report.requests += 1;
                if batch > 1 && pending.len() > 1 {
                    // What is known now, in batches spread over the requests allowed in flight.
                    let free = self.options.concurrency - tasks.len();
                    let n = pending.len().div_ceil(free).clamp(2, batch);
                    let wants: Vec<Want> = pending.drain(..n.min(pending.len())).collect();
                    tasks.spawn(fetch_batch(http, base, wants, policy));
                } else if let Some(want) = pending.pop_front() {
                    tasks.spawn(async move {
                        Ok(BatchOutcome::Records(vec![
                            fetch(http, base, want, policy).await?,
                        ]))
                    });
                }
            }
            let Some(joined) = tasks.join_next().await else {
                break;
            };
            let records: Vec<Fetched> =
                match joined.map_err(|e| RemoteError::Task(e.to_string()))?? {
                    BatchOutcome::Records(records) => records,
                    BatchOutcome::Fallback(wants) => {
                        batch = 0;
                        pending.extend(wants);
                        continue;
                    }
                };
            for got in records {
                report.retries += got.retries;
                if got.want == root {
                    root_version = Some(got.record.version);
                }
                let key = (got.record.serial.0, got.record.version);
                if fetched.contains_key(&key) {
                    // The same record asked for twice (as latest and by its pin) before either came.
                    continue;
                }
                report.bytes += got.len as u64;
                queue.extend(wants(&got.record));
                fetched.insert(key, got.record);
            }
        }
        let root_version = root_version
            .ok_or_else(|| RemoteError::Task("the walk ended without resolving its root".into()))?;
        report.root = (root.serial, root_version);
        report.cached = cached.len();
        report.fetched = fetched.keys().map(|&(s, v)| (Serial(s), v)).collect();
        Ok((report, fetched.into_values().collect()))
    }
}

/// The record `want` names in the local store, if there.
fn local(snap: &Snapshot, want: Want) -> Result<Option<Record>, RemoteError> {
    Ok(snap.get(want.serial, want.version())?)
}

/// What a record references.
fn wants(r: &Record) -> impl Iterator<Item = Want> + '_ {
    r.references.iter().map(|reference| Want {
        serial: reference.serial,
        pin: reference.pinned,
    })
}
