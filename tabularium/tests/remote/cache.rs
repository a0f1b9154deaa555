//! The Primum Tabularium behind a real reverse cache (Debian's `nginx`, started by the test on
//! loopback with a configuration of its own): the first client fills the cache through it, the
//! server is stopped, and a second client with an empty store gets the whole closure from the cache
//! alone. And the server's own caching answers: strong `ETag`s, `Cache-Control`, `304`.

use std::io::Read;
use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support::{World, quick, serve, temp_store};
use tabularium::remote::{Client, Options};
use tabularium::{Serial, Version};

/// An nginx child process; killed when dropped.
struct Nginx {
    child: Child,
    port: u16,
}

impl Drop for Nginx {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn free_port() -> u16 {
    let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    l.local_addr().expect("addr").port()
}

/// nginx as a caching reverse proxy of `upstream` (`HOST:PORT`), with its files in `dir`.
fn start_nginx(dir: &Path, upstream: &str) -> Nginx {
    let nginx = ["/usr/sbin/nginx", "/usr/bin/nginx"]
        .into_iter()
        .find(|p| Path::new(p).exists())
        .expect("nginx is not installed: run scripts/setup.sh (Debian package nginx-light)");
    let port = free_port();
    let d = dir.display();
    let conf = format!(
        r#"daemon off;
master_process off;
worker_processes 1;
pid {d}/nginx.pid;
error_log {d}/error.log warn;
events {{ worker_connections 64; }}
http {{
    log_format cache '$request_method $uri $status $upstream_cache_status';
    access_log {d}/access.log cache;
    client_body_temp_path {d}/body;
    proxy_temp_path {d}/proxy;
    fastcgi_temp_path {d}/fastcgi;
    uwsgi_temp_path {d}/uwsgi;
    scgi_temp_path {d}/scgi;
    proxy_cache_path {d}/cache levels=1:2 keys_zone=tabularium:1m max_size=64m inactive=7d use_temp_path=off;
    server {{
        listen 127.0.0.1:{port};
        location / {{
            proxy_pass http://{upstream};
            proxy_http_version 1.1;
            proxy_cache tabularium;
            proxy_cache_revalidate on;
            proxy_cache_use_stale error timeout http_502 http_503 http_504;
            proxy_connect_timeout 2s;
        }}
    }}
}}
"#
    );
    let path = dir.join("nginx.conf");
    std::fs::write(&path, conf).expect("write nginx.conf");
    let child = Command::new(nginx)
        .arg("-p")
        .arg(dir)
        .arg("-c")
        .arg(&path)
        .arg("-e")
        .arg(dir.join("error.log"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start nginx");
    let mut n = Nginx { child, port };
    let t = Instant::now();
    while TcpStream::connect(("127.0.0.1", port)).is_err() {
        if let Ok(Some(status)) = n.child.try_wait() {
            let mut err = String::new();
            if let Some(mut e) = n.child.stderr.take() {
                let _ = e.read_to_string(&mut err);
            }
            let log = std::fs::read_to_string(dir.join("error.log")).unwrap_or_default();
            panic!("nginx exited ({status}): {err} {log}");
        }
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "nginx did not listen"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    n
}

/// The access log's lines (`METHOD URI STATUS CACHE`), once nginx has written them.
fn access_log(dir: &Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("access.log"))
        .unwrap_or_default()
        .lines()
        .map(str::to_string)
        .collect()
}

#[test]
fn a_second_client_is_served_by_the_cache_with_the_server_stopped() {
    let world = World::build();
    let server = serve(&world);
    let upstream = server.addr().to_string();
    let dir = tempfile::tempdir().expect("tempdir");
    let nginx = start_nginx(dir.path(), &upstream);
    let via_cache = format!("http://127.0.0.1:{}", nginx.port);

    // The first client fetches through the cache by single GETs (batches are never cached).
    let (_d1, first) = temp_store();
    let options = Options {
        batch: 0,
        ..quick()
    };
    let client = Client::with_options(&via_cache, &first, options).expect("client");
    let one = client
        .ensure(Serial(1), Version::Latest)
        .expect("through nginx");
    assert_eq!(one.fetched.len(), 5, "{one:?}");
    let fan = client.ensure(Serial(50), Version::Latest).expect("fan");
    assert_eq!(fan.fetched.len(), 1 + crate::support::FAN as usize);
    let misses = access_log(dir.path())
        .iter()
        .filter(|l| l.starts_with("GET /v1/records/") && l.ends_with("MISS"))
        .count();
    // Every record at least once (the world's car is asked for both as the latest and by its pin).
    assert!(misses > 5 + crate::support::FAN as usize, "{misses}");

    // The Primum Tabularium goes away; the cache still holds every record.
    server.stop().expect("stop");
    assert!(TcpStream::connect(&upstream).is_err(), "the server is down");
    let (_d2, second) = temp_store();
    // Default options: the client tries a batch first, which the cache cannot serve (502 from
    // the dead upstream), and goes on record by record.
    let client = Client::with_options(&via_cache, &second, quick()).expect("client");
    let again = client
        .ensure(Serial(1), Version::Latest)
        .expect("served from the cache");
    assert_eq!(again.fetched, one.fetched);
    let fan_again = client.ensure(Serial(50), Version::Latest).expect("fan");
    assert_eq!(fan_again.fetched, fan.fetched);
    assert_eq!(crate::contents(&second), crate::contents(&first));
    let log = access_log(dir.path());
    let served: Vec<&String> = log
        .iter()
        .skip(misses)
        .filter(|l| l.starts_with("GET /v1/records/"))
        .collect();
    assert_eq!(served.len(), misses, "{log:#?}");
    assert!(
        served
            .iter()
            .all(|l| l.ends_with(" 200 HIT") || l.ends_with(" 200 STALE")),
        "{log:#?}"
    );
    // Exact versions are fresh for a year: those are plain hits.
    assert!(
        served
            .iter()
            .filter(|l| !l.contains("/latest"))
            .all(|l| l.ends_with("HIT")),
        "{log:#?}"
    );
    assert!(
        log.iter()
            .any(|l| l.starts_with("POST /v1/batch") && l.contains(" 502 ")),
        "the batch was tried and failed at the cache: {log:#?}"
    );
}

#[test]
fn records_carry_strong_etags_and_cache_headers_and_answer_304() {
    let world = World::build();
    let server = serve(&world);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("runtime");
    rt.block_on(async {
        let http = reqwest::Client::new();
        let get = |path: &str, tag: Option<&str>| {
            let mut r = http.get(format!("{}{path}", server.url()));
            if let Some(t) = tag {
                r = r.header("if-none-match", t);
            }
            r.send()
        };
        for (path, control) in [
            ("/v1/records/10/1", "public, max-age=31536000, immutable"),
            (
                "/v1/records/10/latest",
                "public, max-age=5, stale-if-error=604800",
            ),
            ("/v1/records/10/versions", "no-cache"),
            ("/v1/legions", "no-cache"),
        ] {
            let resp = get(path, None).await.expect("get");
            assert_eq!(resp.status(), 200, "{path}");
            let header = |name: &str| {
                resp.headers()
                    .get(name)
                    .and_then(|v| v.to_str().ok())
                    .unwrap_or_default()
                    .to_string()
            };
            let tag = header("etag");
            assert_eq!(header("cache-control"), control, "{path}");
            // Strong (no W/), quoted, 64 hex digits.
            assert!(
                tag.len() == 66 && tag.starts_with('"') && tag.ends_with('"'),
                "{path}: {tag}"
            );
            if path.contains("/records/10/1") {
                assert_eq!(tag, format!("\"{}\"", header("x-tabula-sha256")));
            }
            let body = resp.bytes().await.expect("body");
            assert!(!body.is_empty());
            // The same tag: 304 without a body; in a list, or weakly compared, the same.
            for if_none_match in [
                tag.clone(),
                format!("\"00\", {tag}"),
                format!("W/{tag}"),
                "*".to_string(),
            ] {
                let again = get(path, Some(&if_none_match)).await.expect("get");
                assert_eq!(again.status(), 304, "{path} {if_none_match}");
                let h = again
                    .headers()
                    .get("etag")
                    .and_then(|v| v.to_str().ok())
                    .map(str::to_string);
                assert_eq!(h.as_deref(), Some(tag.as_str()));
                assert!(again.bytes().await.expect("body").is_empty());
            }
            let other = get(path, Some("\"0000\"")).await.expect("get");
            assert_eq!(other.status(), 200, "{path}: another tag");
        }
        // Another version has another tag.
        let t1 = get("/v1/records/10/1", None).await.expect("v1");
        let t2 = get("/v1/records/10/2", None).await.expect("v2");
        assert_ne!(t1.headers().get("etag"), t2.headers().get("etag"));
        // The batch route: many records in one answer, never cached; bad bodies are 400.
        let batch = http
            .post(format!("{}/v1/batch", server.url()))
            .body(r#"{"records": [{"serial": 10, "version": 1}, {"serial": 20, "version": null}]}"#)
            .send()
            .await
            .expect("batch");
        assert_eq!(batch.status(), 200);
        assert_eq!(
            batch
                .headers()
                .get("cache-control")
                .and_then(|v| v.to_str().ok()),
            Some("no-store")
        );
        let bad = http
            .post(format!("{}/v1/batch", server.url()))
            .body(r#"{"records": [{"serial": -1}]}"#)
            .send()
            .await
            .expect("batch");
        assert_eq!(bad.status(), 400);
        assert!(bad.text().await.expect("text").contains("records[0]"));
    });
}

#[test]
fn batches_fetch_the_closure_in_few_requests() {
    let world = World::build();
    let server = serve(&world);
    let (_dir, local) = temp_store();
    let client = Client::with_options(&server.url(), &local, quick()).expect("client");
    let report = client.ensure(Serial(50), Version::Latest).expect("fan");
    assert_eq!(report.fetched.len(), 1 + crate::support::FAN as usize);
    // The root by its GET, then its 32 leaves in at most 8 batches (one per request in flight).
    assert!(report.requests <= 1 + 8, "{report:?}");
    let (_d2, single) = temp_store();
    let options = Options {
        batch: 0,
        ..quick()
    };
    let one_by_one = Client::with_options(&server.url(), &single, options).expect("client");
    let r = one_by_one.ensure(Serial(50), Version::Latest).expect("fan");
    assert_eq!(r.requests, 1 + crate::support::FAN as u32);
    assert_eq!(crate::contents(&single), crate::contents(&local));
}
