//! Ermes over NATS (feature `nats`): envelopes between processes and machines through a NATS server
//! (Debian `nats-server`), with the maintained `async-nats` client, in the one wire encoding of the
//! logs ([`crate::wire::encode_packet`]: header, length, CRC-32, payload), so a message on the network
//! is versioned and checked exactly as a recorded one.
//!
//! # Subjects
//!
//! Each destination address has one subject, under a prefix (default `ermes`) and the wire version,
//! so processes of different wire versions never read each other's messages:
//!
//! | address | subject |
//! | --- | --- |
//! | `Tabula(InstanceId(7))` | `ermes.v18.tabula.7` |
//! | `Subsystem(Nucleus)` | `ermes.v18.nucleus` |
//! | `Subsystem(Specus)` | `ermes.v18.specus` |
//! | `Group(3)` | `ermes.v18.group.3` |
//!
//! Request/reply (picking, queries) uses NATS's own: [`NatsBus::request`] publishes with a reply
//! inbox and waits; the receiver answers with [`NatsBus::respond`] on [`Incoming::reply`].
//!
//! # Guarantees and policy
//!
//! - **Malformed or foreign messages are rejected and counted, never delivered**: a payload that is not
//!   one well-formed record of this wire version, or whose envelope is not addressed to the inbox's
//!   address, is dropped and counted in [`NatsInbox::rejected`].
//! - **Credentials** come from the configuration ([`NatsAuth`], e.g. from the environment by
//!   [`NatsAuth::from_env`]), never from the repository; a refused credential is
//!   [`NatsError::Connect`] naming the URL. What a client may publish is the server's business
//!   (its per-user `permissions`); every client needs `_INBOX.>` (replies, and the probe by which
//!   [`NatsBus::subscribe`] waits until the server has the subscription).
//! - **Reconnection**: the client reconnects by itself when the server goes away and comes back;
//!   messages published while it is away are buffered by the client up to its limit, and
//!   subscriptions are restored. NATS core delivery is at most once: what the server never got is
//!   lost, which [`NatsBus::disconnects`] makes visible.
//! - **Duplicates and order**: a sender's envelopes carry increasing sequence numbers; an inbox drops
//!   one whose number equals the last from the same sender ([`NatsInbox::duplicates`]) and counts
//!   those that arrive below it ([`NatsInbox::out_of_order`]) — NATS keeps one publisher's order on a
//!   subject, so either means a resend or a second path.
//! - **Slow consumers**: each inbox holds at most [`INBOX_CAPACITY`] envelopes; beyond it the client
//!   drops what comes for that inbox (NATS's slow-consumer policy: the publisher and the other inboxes
//!   are not held up, memory stays bounded) and counts it ([`NatsBus::slow_consumer_events`]).
//!
//! The API is blocking (on a tokio runtime of two worker threads shared by the process's connections),
//! like the Tabularium's client.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use futures_util::{FutureExt, StreamExt};

use crate::address::{Address, Subsystem};
use crate::message::Envelope;
use crate::wire::{self, VERSION, WireError};

/// How a client proves who it is.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum NatsAuth {
    /// No credential (a server without authorisation).
    #[default]
    None,
    /// A token.
    Token(String),
    /// A user name and password.
    UserPassword { user: String, password: String },
}

impl NatsAuth {
    /// `ULTRAPORT_NATS_TOKEN`, else `ULTRAPORT_NATS_USER` with `ULTRAPORT_NATS_PASSWORD`, else none.
    pub fn from_env() -> NatsAuth {
        let var = |k| std::env::var(k).ok().filter(|v: &String| !v.is_empty());
        if let Some(t) = var("ULTRAPORT_NATS_TOKEN") {
            return NatsAuth::Token(t);
        }
        match (var("ULTRAPORT_NATS_USER"), var("ULTRAPORT_NATS_PASSWORD")) {
            (Some(user), Some(password)) => NatsAuth::UserPassword { user, password },
            _ => NatsAuth::None,
        }
    }
}

/// Why a NATS operation failed; each names the URL or subject.
#[derive(Debug, thiserror::Error)]
pub enum NatsError {
    #[error("cannot start the NATS client's runtime: {0}")]
    Runtime(std::io::Error),
    #[error("cannot connect to the NATS server at {url}: {reason}")]
    Connect { url: String, reason: String },
    #[error("publishing on `{subject}`: {reason}")]
    Publish { subject: String, reason: String },
    #[error("subscribing to `{subject}`: {reason}")]
    Subscribe { subject: String, reason: String },
    #[error("request on `{subject}`: {reason}")]
    Request { subject: String, reason: String },
    #[error("the answer to the request on `{subject}` is not an Ermes packet: {source}")]
    BadReply { subject: String, source: WireError },
    #[error("the message does not encode: {0}")]
    Encode(WireError),
}

/// A connection to a NATS server carrying Ermes envelopes.
#[derive(Debug)]
pub struct NatsBus {
    runtime: &'static tokio::runtime::Runtime,
    client: async_nats::Client,
    url: String,
    prefix: String,
    disconnects: Arc<AtomicU64>,
    slow_consumer: Arc<AtomicU64>,
}

/// Envelopes an inbox holds before the client drops what comes for it (the slow-consumer policy).
pub const INBOX_CAPACITY: usize = 8192;

/// A message that arrived on an inbox.
#[derive(Debug, Clone, PartialEq)]
pub struct Incoming {
    pub envelope: Envelope,
    /// Where to answer, for a request ([`NatsBus::respond`]).
    pub reply: Option<String>,
    /// The subject it came on (for an inbox of a wildcard pattern, which subject matched:
    /// [`NatsBus::visitor_subject`]); the client's own, moved, so taking it costs nothing.
    pub subject: async_nats::Subject,
}

/// How many requests' reply subjects an inbox remembers to drop a second delivery of one.
const SEEN_REQUESTS: usize = 4096;

/// The messages for one address.
#[derive(Debug)]
pub struct NatsInbox {
    address: Address,
    subscriber: async_nats::Subscriber,
    rejected: u64,
    last_rejection: Option<String>,
    /// The sequence number of the last envelope delivered from each sender.
    last_seq: HashMap<Address, u64>,
    /// The reply subjects of the latest requests taken (at most [`SEEN_REQUESTS`]): a request is
    /// told apart by where its answer goes, not by its sender's numbering (processes that ask
    /// from the same address number their requests alike).
    seen_requests: std::collections::VecDeque<String>,
    seen_request_set: std::collections::HashSet<String>,
    duplicates: u64,
    out_of_order: u64,
}

/// The process's NATS runtime: two worker threads shared by every connection, so that connections
/// live (answer the server's pings, reconnect, send what was published) between calls, and a
/// process with many connections (a bench of a hundred ultranauts) does not run a thread pool each.
fn shared_runtime() -> Result<&'static tokio::runtime::Runtime, NatsError> {
    static RUNTIME: std::sync::OnceLock<std::io::Result<tokio::runtime::Runtime>> =
        std::sync::OnceLock::new();
    RUNTIME
        .get_or_init(|| {
            tokio::runtime::Builder::new_multi_thread()
                .worker_threads(2)
                .thread_name("ermes-nats")
                .enable_all()
                .build()
        })
        .as_ref()
        .map_err(|e| NatsError::Runtime(std::io::Error::new(e.kind(), e.to_string())))
}

impl NatsBus {
    /// Connects to `url` (`nats://host:port`) with `auth`, subjects under `prefix` (`ermes` unless
    /// several worlds share a server).
    pub fn connect(url: &str, auth: &NatsAuth, prefix: &str) -> Result<NatsBus, NatsError> {
        let runtime = shared_runtime()?;
        let disconnects = Arc::new(AtomicU64::new(0));
        let slow_consumer = Arc::new(AtomicU64::new(0));
        let (lost, slow) = (disconnects.clone(), slow_consumer.clone());
        let mut options = async_nats::ConnectOptions::new()
            .name("ultraport-ermes")
            .connection_timeout(Duration::from_secs(5))
            .subscription_capacity(INBOX_CAPACITY)
            .event_callback(move |event| {
                let (lost, slow) = (lost.clone(), slow.clone());
                async move {
                    match event {
                        async_nats::Event::Disconnected => {
                            lost.fetch_add(1, Ordering::Relaxed);
                        }
                        async_nats::Event::SlowConsumer(_) => {
                            slow.fetch_add(1, Ordering::Relaxed);
                        }
                        _ => {}
                    }
                }
            });
        options = match auth {
            NatsAuth::None => options,
            NatsAuth::Token(t) => options.token(t.clone()),
            NatsAuth::UserPassword { user, password } => {
                options.user_and_password(user.clone(), password.clone())
            }
        };
        let client = runtime
            .block_on(options.connect(url))
            .map_err(|e| NatsError::Connect {
                url: url.to_string(),
                reason: e.to_string(),
            })?;
        Ok(NatsBus {
            runtime,
            client,
            url: url.to_string(),
            prefix: prefix.to_string(),
            disconnects,
            slow_consumer,
        })
    }

    /// The server's URL.
    pub fn url(&self) -> &str {
        &self.url
    }

    /// The subject of `to` (module doc).
    pub fn subject(&self, to: Address) -> String {
        let p = &self.prefix;
        match to {
            Address::Tabula(id) => format!("{p}.v{VERSION}.tabula.{}", id.0),
            Address::Subsystem(Subsystem::Nucleus) => format!("{p}.v{VERSION}.nucleus"),
            Address::Subsystem(Subsystem::NucleusPart(k)) => {
                format!("{p}.v{VERSION}.nucleus.part.{k}")
            }
            Address::Subsystem(Subsystem::Specus) => format!("{p}.v{VERSION}.specus"),
            Address::Group(g) => format!("{p}.v{VERSION}.group.{g}"),
        }
    }

    /// Publishes `envelope` on its destination's subject.
    pub fn publish(&self, envelope: &Envelope) -> Result<(), NatsError> {
        let subject = self.subject(envelope.to);
        let packet = wire::encode_packet(envelope).map_err(NatsError::Encode)?;
        self.runtime
            .block_on(self.client.publish(subject.clone(), packet.into()))
            .map_err(|e| NatsError::Publish {
                subject,
                reason: e.to_string(),
            })
    }

    /// Waits until everything published so far has been handed to the server.
    pub fn flush(&self) -> Result<(), NatsError> {
        self.runtime
            .block_on(self.client.flush())
            .map_err(|e| NatsError::Publish {
                subject: "(flush)".into(),
                reason: e.to_string(),
            })
    }

    /// The inbox of `address`: every envelope published for it from now on.
    pub fn subscribe(&self, address: Address) -> Result<NatsInbox, NatsError> {
        self.subscribe_subject(self.subject(address), address)
    }

    /// A fresh reply subject of this connection (under `_INBOX.`) and its inbox, which accepts
    /// envelopes for `address`: where a requester hears a stream of answers
    /// ([`NatsBus::publish_request`]), not only the first.
    pub fn reply_inbox(&self, address: Address) -> Result<(String, NatsInbox), NatsError> {
        let subject = self.client.new_inbox();
        let inbox = self.subscribe_subject(subject.clone(), address)?;
        Ok((subject, inbox))
    }

    /// Publishes `envelope` on its destination's subject, answers to go to `reply`.
    pub fn publish_request(&self, envelope: &Envelope, reply: &str) -> Result<(), NatsError> {
        let subject = self.subject(envelope.to);
        let packet = wire::encode_packet(envelope).map_err(NatsError::Encode)?;
        self.runtime
            .block_on(self.client.publish_with_reply(
                subject.clone(),
                reply.to_string(),
                packet.into(),
            ))
            .map_err(|e| NatsError::Publish {
                subject,
                reason: e.to_string(),
            })
    }

    /// The subject of visitor `name`'s `what` (`join`, `input`): `<prefix>.v<version>.visitor.
    /// <name>.<what>`, or `*` for every visitor's. A server's permissions can let each user publish
    /// only on its own name's (`ermes.v18.visitor.al.>`), so a world knows who sent what from the
    /// subject alone. Names are 1 to 64 of `A-Z a-z 0-9 _ -`.
    pub fn visitor_subject(&self, name: &str, what: &str) -> Result<String, NatsError> {
        let ok = |n: &str| {
            (1..=64).contains(&n.len())
                && n.bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
        };
        if name != "*" && !ok(name) {
            return Err(NatsError::Subscribe {
                subject: format!("visitor.{name}"),
                reason: "a visitor's name is 1 to 64 letters, digits, '_' or '-'".into(),
            });
        }
        Ok(format!("{}.v{VERSION}.visitor.{name}.{what}", self.prefix))
    }

    /// The visitor name in a subject of [`NatsBus::visitor_subject`].
    pub fn visitor_of(&self, subject: &str) -> Option<String> {
        let rest = subject.strip_prefix(&format!("{}.v{VERSION}.visitor.", self.prefix))?;
        rest.split_once('.').map(|(name, _)| name.to_string())
    }

    /// An inbox of every envelope for `address` published on subjects matching `pattern` (NATS
    /// wildcards) from now on.
    pub fn subscribe_pattern(
        &self,
        pattern: &str,
        address: Address,
    ) -> Result<NatsInbox, NatsError> {
        self.subscribe_subject(pattern.to_string(), address)
    }

    /// Publishes `envelope` on `subject` (not its destination's), answers, if `reply`, to it.
    pub fn publish_on(
        &self,
        subject: &str,
        envelope: &Envelope,
        reply: Option<&str>,
    ) -> Result<(), NatsError> {
        let packet = wire::encode_packet(envelope).map_err(NatsError::Encode)?;
        let subject = subject.to_string();
        let sent = match reply {
            Some(r) => self.runtime.block_on(self.client.publish_with_reply(
                subject.clone(),
                r.to_string(),
                packet.into(),
            )),
            None => self
                .runtime
                .block_on(self.client.publish(subject.clone(), packet.into())),
        };
        sent.map_err(|e| NatsError::Publish {
            subject,
            reason: e.to_string(),
        })
    }

    fn subscribe_subject(&self, subject: String, address: Address) -> Result<NatsInbox, NatsError> {
        let subscriber = self
            .runtime
            .block_on(async {
                let s = self.client.subscribe(subject.clone()).await?;
                // The server handles one connection's commands in order: once a message sent
                // after the subscription has come back through a probe subscription, the
                // subscription is in place, and nothing published from now on misses it. (A
                // flush only empties this side's buffer.)
                let probe = self.client.new_inbox();
                let mut echo = self.client.subscribe(probe.clone()).await?;
                self.client.publish(probe, Vec::new().into()).await?;
                let back = tokio::time::timeout(Duration::from_secs(10), echo.next()).await;
                if !matches!(back, Ok(Some(_))) {
                    return Err("the server did not confirm the subscription within 10 s".into());
                }
                Ok::<_, Box<dyn std::error::Error + Send + Sync>>(s)
            })
            .map_err(|e| NatsError::Subscribe {
                subject,
                reason: e.to_string(),
            })?;
        Ok(NatsInbox {
            address,
            subscriber,
            rejected: 0,
            last_rejection: None,
            last_seq: HashMap::new(),
            seen_requests: std::collections::VecDeque::new(),
            seen_request_set: std::collections::HashSet::new(),
            duplicates: 0,
            out_of_order: 0,
        })
    }

    /// The next envelope for `inbox` within `timeout` (`None` when none came); malformed or
    /// misaddressed packets are counted and skipped.
    pub fn recv(
        &self,
        inbox: &mut NatsInbox,
        timeout: Duration,
    ) -> Result<Option<Incoming>, NatsError> {
        let deadline = tokio::time::Instant::now() + timeout;
        // What has already arrived is taken without entering the runtime (no wake-up, no park).
        while let Some(ready) = inbox.subscriber.next().now_or_never() {
            let Some(message) = ready else {
                return Ok(None);
            };
            if let Some(incoming) = inbox.accept(message) {
                return Ok(Some(incoming));
            }
        }
        self.runtime.block_on(async {
            loop {
                let next = tokio::time::timeout_at(deadline, inbox.subscriber.next()).await;
                let Ok(Some(message)) = next else {
                    return Ok(None);
                };
                if let Some(incoming) = inbox.accept(message) {
                    return Ok(Some(incoming));
                }
            }
        })
    }

    /// Publishes `envelope` as a request and waits up to `timeout` for the answer.
    pub fn request(&self, envelope: &Envelope, timeout: Duration) -> Result<Envelope, NatsError> {
        let subject = self.subject(envelope.to);
        let packet = wire::encode_packet(envelope).map_err(NatsError::Encode)?;
        let answer = self
            .runtime
            .block_on(async {
                tokio::time::timeout(timeout, self.client.request(subject.clone(), packet.into()))
                    .await
            })
            .map_err(|_| NatsError::Request {
                subject: subject.clone(),
                reason: format!("no answer within {timeout:?}"),
            })?
            .map_err(|e| NatsError::Request {
                subject: subject.clone(),
                reason: e.to_string(),
            })?;
        wire::decode_packet(&answer.payload)
            .map_err(|source| NatsError::BadReply { subject, source })
    }

    /// Answers a request on its reply subject.
    pub fn respond(&self, reply: &str, envelope: &Envelope) -> Result<(), NatsError> {
        let packet = wire::encode_packet(envelope).map_err(NatsError::Encode)?;
        self.runtime
            .block_on(self.client.publish(reply.to_string(), packet.into()))
            .map_err(|e| NatsError::Publish {
                subject: reply.to_string(),
                reason: e.to_string(),
            })
    }

    /// Times the connection to the server was lost since connecting (each time, what was in
    /// flight may be lost: NATS core delivery is at most once).
    pub fn disconnects(&self) -> u64 {
        self.disconnects.load(Ordering::Relaxed)
    }

    /// Times an inbox of this connection was full and the client dropped what came for it (a
    /// lower bound on such events: the client reports them without waiting).
    pub fn slow_consumer_events(&self) -> u64 {
        self.slow_consumer.load(Ordering::Relaxed)
    }
}

impl NatsInbox {
    /// The envelope of a message for this inbox, or `None` (counted) when it is not one.
    fn accept(&mut self, message: async_nats::Message) -> Option<Incoming> {
        let subject = message.subject;
        // The server's word that a request found no subscriber (sent to its reply subject): the
        // request was not taken, which the requester sees as no answer, not a foreign packet.
        if message.status == Some(async_nats::StatusCode::NO_RESPONDERS) {
            return None;
        }
        match wire::decode_packet(&message.payload) {
            Ok(envelope) if envelope.to == self.address => match message.reply {
                Some(reply) => self.admit_request(reply.as_str()).then(|| Incoming {
                    envelope,
                    reply: Some(reply.to_string()),
                    subject,
                }),
                None => self.admit(&envelope).then_some(Incoming {
                    envelope,
                    reply: None,
                    subject,
                }),
            },
            Ok(envelope) => {
                self.reject(format!(
                    "an envelope for {} on the subject of {}",
                    envelope.to, self.address
                ));
                None
            }
            Err(e) => {
                self.reject(e.to_string());
                None
            }
        }
    }

    /// Duplicate and order detection per sender (a sender's envelopes carry increasing sequence
    /// numbers from its bus): the same sequence number again is a duplicate delivery, dropped (so
    /// handling is idempotent) and counted; a lower one is out of order, delivered and counted.
    fn admit(&mut self, envelope: &Envelope) -> bool {
        match self.last_seq.get(&envelope.from).copied() {
            Some(last) if envelope.seq == last => {
                self.duplicates += 1;
                false
            }
            Some(last) if envelope.seq < last => {
                self.out_of_order += 1;
                true
            }
            _ => {
                self.last_seq.insert(envelope.from, envelope.seq);
                true
            }
        }
    }

    /// A request: a duplicate (dropped, counted) when one with the same reply subject came lately.
    fn admit_request(&mut self, reply: &str) -> bool {
        if self.seen_request_set.contains(reply) {
            self.duplicates += 1;
            return false;
        }
        if self.seen_requests.len() == SEEN_REQUESTS
            && let Some(old) = self.seen_requests.pop_front()
        {
            self.seen_request_set.remove(&old);
        }
        self.seen_requests.push_back(reply.to_string());
        self.seen_request_set.insert(reply.to_string());
        true
    }

    /// Envelopes dropped as duplicates (a sender's sequence number seen twice in a row, or a
    /// request's reply subject seen again).
    pub fn duplicates(&self) -> u64 {
        self.duplicates
    }

    /// Envelopes delivered out of their sender's order (a sequence number below one seen before).
    pub fn out_of_order(&self) -> u64 {
        self.out_of_order
    }

    fn reject(&mut self, why: String) {
        self.rejected += 1;
        self.last_rejection = Some(why);
    }

    /// Packets dropped because they were not Ermes envelopes of this wire version for this address.
    pub fn rejected(&self) -> u64 {
        self.rejected
    }

    /// Why the last one was dropped.
    pub fn last_rejection(&self) -> Option<&str> {
        self.last_rejection.as_deref()
    }

    /// The address this inbox receives for.
    pub fn address(&self) -> Address {
        self.address
    }
}
