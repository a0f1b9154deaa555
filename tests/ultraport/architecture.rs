//! ARCHITECTURE.md's crate-graph invariants, checked against the workspace's manifests through
//! `cargo metadata`: each crate's dependencies on other workspace crates (normal, build and dev
//! alike, so that not even a test of `specus` reaches into `nucleus`).

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use crate::support::root;

/// Workspace crate -> the workspace crates it depends on, in any role.
fn workspace_graph() -> BTreeMap<String, BTreeSet<String>> {
    let out = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(root())
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metadata is JSON");
    let packages = meta["packages"].as_array().expect("a package list");
    let names: BTreeSet<String> = packages
        .iter()
        .filter_map(|p| p["name"].as_str().map(str::to_owned))
        .collect();
    packages
        .iter()
        .map(|p| {
            let deps = p["dependencies"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|d| d["name"].as_str())
                .filter(|d| names.contains(*d))
                .map(str::to_owned)
                .collect();
            (p["name"].as_str().unwrap_or_default().to_owned(), deps)
        })
        .collect()
}

/// The workspace crates `krate` may not depend on, by ARCHITECTURE.md's **Invariant:** lines.
fn check(graph: &BTreeMap<String, BTreeSet<String>>, krate: &str, forbidden: &[&str]) {
    let deps = graph
        .get(krate)
        .unwrap_or_else(|| panic!("{krate} is not a workspace crate: {graph:?}"));
    let broken: Vec<&&str> = forbidden.iter().filter(|f| deps.contains(**f)).collect();
    assert!(
        broken.is_empty(),
        "ARCHITECTURE.md says {krate} never depends on {broken:?}; its manifest does ({deps:?})"
    );
}

#[test]
fn the_crate_graph_keeps_the_architecture_invariants() {
    let graph = workspace_graph();
    let all = [
        "ermes",
        "psaltria",
        "tabularium",
        "nucleus",
        "specus",
        "ultraport",
    ];
    for k in all {
        assert!(graph.contains_key(k), "{k} missing from {graph:?}");
    }
    check(&graph, "ermes", &all);
    check(&graph, "tabularium", &all);
    check(
        &graph,
        "psaltria",
        &["nucleus", "ultraport", "specus", "tabularium"],
    );
    check(
        &graph,
        "specus",
        &["nucleus", "psaltria", "tabularium", "ultraport"],
    );
    // The check can fail: the root crate depends on every other one.
    let root_deps = &graph["ultraport"];
    assert!(
        all[..5].iter().all(|k| root_deps.contains(*k)),
        "{root_deps:?}"
    );
}
