//! Ermes between processes: the NATS transport against a real `nats-server` (Debian package, started
//! by each test on a free loopback port with a configuration of its own).
#![cfg(feature = "nats")]

use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use ermes::nats::{NatsAuth, NatsBus, NatsError};
use ermes::{Address, Envelope, InstanceId, Message, Subsystem, Tick};

/// One NATS test at a time: each starts servers and floods them, and on a two-core machine their
/// running side by side starved one another's connections into timeouts.
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// A `nats-server` child; killed when dropped.
struct Server {
    child: Child,
    port: u16,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    l.local_addr().expect("addr").port()
}

/// Starts `nats-server` on `port` with `conf` (the body of a configuration file) in `dir`.
fn start(dir: &Path, port: u16, conf: &str) -> Server {
    let bin = ["/usr/sbin/nats-server", "/usr/bin/nats-server"]
        .into_iter()
        .find(|p| Path::new(p).exists())
        .expect("nats-server is not installed: run scripts/setup.sh (Debian package nats-server)");
    let path = dir.join(format!("nats-{port}.conf"));
    std::fs::write(&path, format!("listen: 127.0.0.1:{port}\n{conf}\n")).expect("conf");
    let child = Command::new(bin)
        .arg("-c")
        .arg(&path)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start nats-server");
    let t = Instant::now();
    while TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "nats-server did not listen"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut server = Server { child, port };
    // A server of another test may hold the port (free ports are found by binding and
    // releasing): then ours has exited and the port belongs to someone else.
    std::thread::sleep(Duration::from_millis(100));
    assert!(
        matches!(server.child.try_wait(), Ok(None)),
        "nats-server on port {port} exited (the port was taken)"
    );
    server
}

/// A server of its own on a free port (another port if one was taken meanwhile).
fn start_fresh(dir: &Path, conf: &str) -> Server {
    for _ in 0..5 {
        let port = free_port();
        if let Ok(s) = std::panic::catch_unwind(|| start(dir, port, conf)) {
            return s;
        }
    }
    panic!("no free port for nats-server after 5 tries");
}

fn url(s: &Server) -> String {
    format!("nats://127.0.0.1:{}", s.port)
}

fn tick(seq: u64, from: Address, to: Address) -> Envelope {
    Envelope {
        seq,
        from,
        to,
        body: Message::Tick(Tick {
            frame: seq,
            time_s: seq as f64 / 25.0,
        }),
    }
}

const SPECUS: Address = Address::Subsystem(Subsystem::Specus);
const WAIT: Duration = Duration::from_secs(5);

#[test]
fn envelopes_cross_the_server_intact_and_in_order() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let server = start_fresh(dir.path(), "");
    let a = NatsBus::connect(&url(&server), &NatsAuth::None, "ermes").expect("a");
    let b = NatsBus::connect(&url(&server), &NatsAuth::None, "ermes").expect("b");
    assert_eq!(
        a.subject(SPECUS),
        format!("ermes.v{}.specus", ermes::wire::VERSION)
    );
    assert_eq!(
        a.subject(Address::Tabula(InstanceId(7))),
        format!("ermes.v{}.tabula.7", ermes::wire::VERSION)
    );
    let mut inbox = b.subscribe(SPECUS).expect("subscribe");
    let sent: Vec<Envelope> = (0..200)
        .map(|i| tick(i, Address::Tabula(InstanceId(3)), SPECUS))
        .collect();
    for e in &sent {
        a.publish(e).expect("publish");
    }
    a.flush().expect("flush");
    let mut got = Vec::new();
    while got.len() < sent.len() {
        match b.recv(&mut inbox, WAIT).expect("recv") {
            Some(m) => got.push(m.envelope),
            None => panic!("only {} of {} arrived", got.len(), sent.len()),
        }
    }
    assert_eq!(got, sent, "the same envelopes, in order (one publisher)");
    assert_eq!(inbox.rejected(), 0);
    // Nothing for another address arrives here.
    a.publish(&tick(9, SPECUS, Address::Tabula(InstanceId(4))))
        .expect("publish");
    a.flush().expect("flush");
    assert!(
        b.recv(&mut inbox, Duration::from_millis(200))
            .expect("recv")
            .is_none()
    );
}

#[test]
fn malformed_and_foreign_packets_are_rejected_and_counted() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let server = start_fresh(dir.path(), "");
    let bus = NatsBus::connect(&url(&server), &NatsAuth::None, "ermes").expect("bus");
    let mut inbox = bus.subscribe(SPECUS).expect("subscribe");
    let subject = bus.subject(SPECUS);
    let good = ermes::wire::encode_packet(&tick(1, SPECUS, SPECUS)).expect("encode");
    let mut flipped = good.clone();
    let last = flipped.len() - 1;
    flipped[last] ^= 0x40;
    let mut old = good.clone();
    old[4] = 3; // another wire version
    let foreign = ermes::wire::encode_packet(&tick(2, SPECUS, Address::Group(1))).expect("enc");
    let raw = async_nats_publish(
        &url(&server),
        &subject,
        vec![
            b"not ermes".to_vec(),
            flipped,
            old,
            good[..good.len() - 3].to_vec(),
            foreign,
            good.clone(),
        ],
    );
    assert!(raw.is_ok(), "{raw:?}");
    let m = bus
        .recv(&mut inbox, WAIT)
        .expect("recv")
        .expect("the good one");
    assert_eq!(m.envelope, tick(1, SPECUS, SPECUS));
    assert_eq!(inbox.rejected(), 5, "{:?}", inbox.last_rejection());
    assert!(
        bus.recv(&mut inbox, Duration::from_millis(200))
            .expect("recv")
            .is_none()
    );
    // A duplicate delivery is dropped (idempotent) and counted; an older one is counted.
    let p = |seq| ermes::wire::encode_packet(&tick(seq, SPECUS, SPECUS)).expect("encode");
    let raw = async_nats_publish(&url(&server), &subject, vec![p(5), p(5), p(3), p(6)]);
    assert!(raw.is_ok(), "{raw:?}");
    let seqs: Vec<u64> = (0..3)
        .map(|_| {
            bus.recv(&mut inbox, WAIT)
                .expect("recv")
                .expect("delivered")
                .envelope
                .seq
        })
        .collect();
    assert_eq!(seqs, [5, 3, 6]);
    assert_eq!((inbox.duplicates(), inbox.out_of_order()), (1, 1));
}

/// Publishes raw payloads with a plain client, as a foreign or broken process would.
fn async_nats_publish(url: &str, subject: &str, payloads: Vec<Vec<u8>>) -> Result<(), String> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    rt.block_on(async {
        let c = async_nats::connect(url).await.map_err(|e| e.to_string())?;
        for p in payloads {
            c.publish(subject.to_string(), p.into())
                .await
                .map_err(|e| e.to_string())?;
        }
        c.flush().await.map_err(|e| e.to_string())
    })
}

#[test]
fn requests_are_answered_and_silence_is_a_timeout() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let server = start_fresh(dir.path(), "");
    let u = url(&server);
    let specus = NatsBus::connect(&u, &NatsAuth::None, "ermes").expect("specus");
    let mut inbox = specus.subscribe(SPECUS).expect("subscribe");
    let viewer = std::thread::spawn(move || {
        let bus = NatsBus::connect(&u, &NatsAuth::None, "ermes").expect("viewer");
        let ask = Envelope {
            seq: 1,
            from: Address::Tabula(InstanceId(1)),
            to: SPECUS,
            body: Message::PickRequest {
                x: 10,
                y: 20,
                reply_to: Address::Tabula(InstanceId(1)),
            },
        };
        bus.request(&ask, WAIT)
    });
    let asked = specus
        .recv(&mut inbox, WAIT)
        .expect("recv")
        .expect("request");
    let reply = asked.reply.expect("a reply subject");
    let answer = Envelope {
        seq: 2,
        from: SPECUS,
        to: Address::Tabula(InstanceId(1)),
        body: Message::PickReply {
            x: 10,
            y: 20,
            node: None,
            tabula: Some(InstanceId(5)),
        },
    };
    specus.respond(&reply, &answer).expect("respond");
    let got = viewer.join().expect("thread").expect("answer");
    assert_eq!(got, answer);
    // Nobody answers on a subject without subscribers: a clear error naming it.
    let err = specus
        .request(
            &tick(3, SPECUS, Address::Group(77)),
            Duration::from_millis(300),
        )
        .expect_err("no responder");
    assert!(err.to_string().contains("group.77"), "{err}");
}

#[test]
fn credentials_are_checked_and_a_client_may_publish_only_on_its_subjects() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let v = ermes::wire::VERSION;
    // Two ultranauts: each may publish only for its own avatar's tabula (and to Specus); both
    // may read everything.
    let conf = format!(
        r#"authorization {{
  users = [
    {{ user: "ann", password: "ann-secret", permissions: {{ publish: ["ermes.v{v}.tabula.1", "ermes.v{v}.specus", "_INBOX.>"], subscribe: ">" }} }}
    {{ user: "bob", password: "bob-secret", permissions: {{ publish: ["ermes.v{v}.tabula.2", "_INBOX.>"], subscribe: ">" }} }}
  ]
}}"#
    );
    let server = start_fresh(dir.path(), &conf);
    let u = url(&server);
    let creds = |user: &str, password: &str| NatsAuth::UserPassword {
        user: user.into(),
        password: password.into(),
    };
    match NatsBus::connect(&u, &creds("ann", "wrong"), "ermes") {
        Err(NatsError::Connect { url, reason }) => {
            assert_eq!(url, u);
            assert!(!reason.is_empty());
        }
        other => panic!("a wrong password must be refused: {other:?}"),
    }
    assert!(NatsBus::connect(&u, &NatsAuth::None, "ermes").is_err());
    let ann = NatsBus::connect(&u, &creds("ann", "ann-secret"), "ermes").expect("ann");
    let bob = NatsBus::connect(&u, &creds("bob", "bob-secret"), "ermes").expect("bob");
    let mut specus = ann.subscribe(SPECUS).expect("subscribe");
    let mut ann_avatar = ann.subscribe(Address::Tabula(InstanceId(1))).expect("sub");
    // Bob may not send scene-graph messages to Specus, nor messages to Ann's avatar: the server
    // drops them (a permissions violation), nothing arrives.
    let _ = bob.publish(&tick(1, Address::Tabula(InstanceId(2)), SPECUS));
    let _ = bob.publish(&tick(
        2,
        Address::Tabula(InstanceId(2)),
        Address::Tabula(InstanceId(1)),
    ));
    let _ = bob.flush();
    assert!(
        ann.recv(&mut specus, Duration::from_millis(300))
            .expect("recv")
            .is_none()
    );
    assert!(
        ann.recv(&mut ann_avatar, Duration::from_millis(300))
            .expect("recv")
            .is_none()
    );
    // Ann may.
    ann.publish(&tick(3, Address::Tabula(InstanceId(1)), SPECUS))
        .expect("ann");
    ann.flush().expect("flush");
    let m = ann.recv(&mut specus, WAIT).expect("recv").expect("ann's");
    assert_eq!(m.envelope.seq, 3);
}

#[test]
fn a_restarted_server_is_reconnected_and_the_loss_is_reported() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let server = start_fresh(dir.path(), "");
    let port = server.port;
    let u = url(&server);
    let a = NatsBus::connect(&u, &NatsAuth::None, "ermes").expect("a");
    let b = NatsBus::connect(&u, &NatsAuth::None, "ermes").expect("b");
    let mut inbox = b.subscribe(SPECUS).expect("subscribe");
    a.publish(&tick(1, SPECUS, SPECUS)).expect("before");
    a.flush().expect("flush");
    assert!(b.recv(&mut inbox, WAIT).expect("recv").is_some());
    drop(server);
    // While the server is away, publishing does not fail hard (the client buffers), and nothing
    // panics.
    let _ = a.publish(&tick(2, SPECUS, SPECUS));
    std::thread::sleep(Duration::from_millis(300));
    let _server = start(dir.path(), port, "");
    // Both clients come back by themselves; the subscription is restored.
    let t = Instant::now();
    let mut got = None;
    let mut seq = 100;
    while got.is_none() && t.elapsed() < Duration::from_secs(15) {
        let _ = a.publish(&tick(seq, SPECUS, SPECUS));
        let _ = a.flush();
        got = b
            .recv(&mut inbox, Duration::from_millis(200))
            .expect("recv")
            .filter(|m| m.envelope.seq >= 100);
        seq += 1;
    }
    assert!(got.is_some(), "no message after the restart");
    assert!(
        a.disconnects() >= 1 && b.disconnects() >= 1,
        "the loss is visible"
    );
}

#[test]
fn a_slow_consumer_loses_messages_boundedly_and_it_is_counted() {
    let _serial = serial();
    let dir = tempfile::tempdir().expect("tempdir");
    let server = start_fresh(dir.path(), "");
    let a = NatsBus::connect(&url(&server), &NatsAuth::None, "ermes").expect("a");
    let b = NatsBus::connect(&url(&server), &NatsAuth::None, "ermes").expect("b");
    let mut inbox = b.subscribe(SPECUS).expect("subscribe");
    let n = 4 * ermes::nats::INBOX_CAPACITY as u64;
    for i in 0..n {
        a.publish(&tick(i, SPECUS, SPECUS)).expect("publish");
    }
    a.flush().expect("flush");
    // Nobody read while they came: the inbox kept at most its capacity (plus what was on its way
    // into it), the rest was dropped and the client said so.
    let t = Instant::now();
    while b.slow_consumer_events() == 0 && t.elapsed() < WAIT {
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut got = 0u64;
    while b
        .recv(&mut inbox, Duration::from_millis(300))
        .expect("recv")
        .is_some()
    {
        got += 1;
    }
    assert!(got > 0 && got < n, "{got} of {n}");
    assert!(b.slow_consumer_events() >= 1);
    // The connection still works.
    a.publish(&tick(n, SPECUS, SPECUS)).expect("publish");
    a.flush().expect("flush");
    assert!(b.recv(&mut inbox, WAIT).expect("recv").is_some());
}
