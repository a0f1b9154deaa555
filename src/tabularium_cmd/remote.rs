//! `ultraport tabularium serve --addr HOST:PORT` and `ultraport tabularium fetch SERIAL[@VERSION]
//! --remote URL`: the Primum Tabularium's command line (protocol and client in `tabularium::remote`).
//!
//! `serve` prints `listening on http://ADDR` (the real port when `--addr` has port 0) once it accepts
//! connections, then serves until the process is stopped. `fetch` prints what it fetched; a tabula that
//! is already stored with its whole closure needs no server at all.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use tabularium::remote::{self, Client, FetchReport, Options};
use tabularium::{Serial, Store, Version};

#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// The address to listen on; port 0 picks a free port (the address is printed).
    #[arg(long, default_value = "127.0.0.1:7410")]
    addr: String,
}

#[derive(Debug, clap::Args)]
pub struct FetchArgs {
    /// `SERIAL` or `SERIAL@VERSION` (default: the latest version).
    target: String,
    /// The Primum Tabularium, e.g. `http://127.0.0.1:7410`.
    #[arg(long, value_name = "URL")]
    remote: String,
    /// Requests in flight at once.
    #[arg(long, default_value_t = 8)]
    concurrency: usize,
    /// The most records asked for in one batch request; 0 fetches each record by its own GET,
    /// which is what an HTTP cache between here and the server can serve.
    #[arg(long, default_value_t = 256)]
    batch: usize,
}

pub fn serve(store: Store, path: &Path, args: &ServeArgs) -> Result<()> {
    let tabulae = store.list()?.len();
    let server = remote::spawn(store, &args.addr)?;
    // One write, so a reader that stops after the first line never sees a broken pipe.
    print!(
        "listening on {}\nserving {tabulae} tabulae from {}\n",
        server.url(),
        path.display()
    );
    std::io::stdout().flush().context("writing to stdout")?;
    server.wait()?;
    Ok(())
}

pub fn fetch(store: &Store, args: &FetchArgs) -> Result<()> {
    let (serial, version) = match args.target.split_once('@') {
        None => (args.target.as_str(), Version::Latest),
        Some((s, v)) => {
            let v = v
                .trim_start_matches('v')
                .parse::<u64>()
                .with_context(|| format!("`{v}` is not a version number"))?;
            (s, Version::Exact(v))
        }
    };
    let serial = super::parse_serial(store, serial)?;
    let options = Options {
        concurrency: args.concurrency,
        batch: args.batch,
        ..Options::default()
    };
    ensure(store, &args.remote, serial, version, options)?;
    Ok(())
}

/// Fetches what is missing of `serial`'s closure and prints a summary.
pub fn ensure(
    store: &Store,
    url: &str,
    serial: Serial,
    version: Version,
    options: Options,
) -> Result<FetchReport> {
    let client = Client::with_options(url, store, options)?;
    let t = std::time::Instant::now();
    let report = client
        .ensure(serial, version)
        .with_context(|| format!("fetching tabula {serial} ({version}) from {url}"))?;
    for (s, v) in &report.fetched {
        println!("fetched {s} v{v}");
    }
    println!(
        "fetched {} record(s), {} bytes, from {} in {:.2} s ({} requests, {} already stored, {} \
         retries); tabula {} v{} is ready",
        report.fetched.len(),
        report.bytes,
        client.url(),
        t.elapsed().as_secs_f64(),
        report.requests,
        report.cached,
        report.retries,
        report.root.0,
        report.root.1
    );
    Ok(report)
}
