//! `play --bus nats://HOST:PORT`: the Nucleus's scene-graph stream reaches Specus through a NATS
//! server instead of in process; with `--serve` it goes to the `ultraport watch` processes that
//! render it elsewhere.
//!
//! Each batch of envelopes a tick (or the start-up, a pick, an input) produced for Specus is
//! published on Specus's subject (`ermes.v<wire version>.specus`, [`ermes::nats`]) in the wire
//! encoding of the logs, and Specus applies what its subscription receives, in the order it
//! arrives — so what is drawn is what came over the network, and a lost, reordered, malformed or
//! foreign message is an error naming the frame and the server, never a silently different
//! picture. Tabula-to-tabula messages stay inside the Nucleus. Credentials come from
//! `ULTRAPORT_NATS_TOKEN` or `ULTRAPORT_NATS_USER`/`_PASSWORD` ([`ermes::nats::NatsAuth`]).

use std::time::Duration;

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus, NatsInbox};
use ermes::{Envelope, Message};

use crate::session::SPECUS;

/// How long Specus waits for a batch to come back before it calls it lost.
const TIMEOUT: Duration = Duration::from_secs(10);

/// The NATS leg between the Nucleus and Specus.
pub struct SpecusLink {
    bus: NatsBus,
    /// Specus's subscription in this process; `None` when serving other processes (`--serve`).
    inbox: Option<NatsInbox>,
    /// Envelopes sent and received (the frame statistics of the leg).
    pub relayed: u64,
    /// Marks sent (`--serve`).
    marks: u64,
}

impl std::fmt::Debug for SpecusLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpecusLink")
            .field("url", &self.bus.url())
            .field("relayed", &self.relayed)
            .finish()
    }
}

impl std::fmt::Display for SpecusLink {
    /// The leg's summary line: how many scene-graph messages went through which server.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "bus: {} scene-graph messages {} through {}",
            self.relayed,
            if self.serving() {
                "published for watchers"
            } else {
                "reached Specus"
            },
            self.bus.url()
        )
    }
}

impl SpecusLink {
    /// Connects to the server at `url` and subscribes Specus's subject.
    pub fn connect(url: &str) -> Result<SpecusLink> {
        let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
            .with_context(|| format!("--bus {url}"))?;
        let inbox = bus
            .subscribe(SPECUS)
            .with_context(|| format!("--bus {url}: subscribing Specus"))?;
        Ok(SpecusLink {
            bus,
            inbox: Some(inbox),
            relayed: 0,
            marks: 0,
        })
    }

    /// Connects to the server at `url` to publish the world's scene graph for the Specus of other
    /// processes (`ultraport watch`).
    pub fn serve(url: &str) -> Result<SpecusLink> {
        let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
            .with_context(|| format!("--bus {url}"))?;
        Ok(SpecusLink {
            bus,
            inbox: None,
            relayed: 0,
            marks: 0,
        })
    }

    /// Whether the scene graph goes to other processes (`--serve`).
    pub fn serving(&self) -> bool {
        self.inbox.is_none()
    }

    /// Publishes `body` to Specus (a session mark or a frame's tick) and waits until the server
    /// has it.
    pub fn mark(&mut self, body: Message) -> Result<()> {
        // From Specus's own address, which no scene-graph message has, numbered on their own.
        self.marks += 1;
        let e = Envelope {
            seq: self.marks,
            from: SPECUS,
            to: SPECUS,
            body,
        };
        let url = self.bus.url().to_string();
        self.bus
            .publish(&e)
            .with_context(|| format!("sending to {url}"))?;
        self.bus
            .flush()
            .with_context(|| format!("sending to {url}"))?;
        Ok(())
    }

    /// Sends the scene-graph envelopes of `envelopes` to Specus through the server and returns them
    /// as Specus received them; `what` names the batch in errors (`frame 12`, `start-up`).
    pub fn relay(&mut self, envelopes: &[Envelope], what: &str) -> Result<Vec<Envelope>> {
        let url = self.bus.url().to_string();
        let sent: Vec<&Envelope> = envelopes
            .iter()
            .filter(|e| e.to == SPECUS && matches!(e.body, Message::Sg(_)))
            .collect();
        for e in &sent {
            self.bus
                .publish(e)
                .with_context(|| format!("{what}: sending Ermes message #{} to {url}", e.seq))?;
        }
        self.bus.flush().with_context(|| format!("{what}: {url}"))?;
        let Some(inbox) = self.inbox.as_mut() else {
            // Serving: this process draws its own copy (for picks), others draw what they receive.
            self.relayed += sent.len() as u64;
            return Ok(sent.into_iter().cloned().collect());
        };
        let mut got = Vec::with_capacity(sent.len());
        while got.len() < sent.len() {
            let Some(incoming) = self.bus.recv(inbox, TIMEOUT)? else {
                bail!(
                    "{what}: {} of {} scene-graph messages did not come back from {url} within {} s",
                    sent.len() - got.len(),
                    sent.len(),
                    TIMEOUT.as_secs()
                );
            };
            let e = incoming.envelope;
            let want = sent[got.len()];
            if e.seq != want.seq || e.body != want.body {
                bail!(
                    "{what}: from {url} came Ermes message #{} where #{} was sent next",
                    e.seq,
                    want.seq
                );
            }
            got.push(e);
        }
        if inbox.rejected() > 0 {
            bail!(
                "{what}: {} malformed or foreign packets on Specus's subject at {url} ({})",
                inbox.rejected(),
                inbox.last_rejection().unwrap_or("")
            );
        }
        self.relayed += got.len() as u64;
        Ok(got)
    }
}
