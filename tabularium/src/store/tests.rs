//! Store tests on real redb files in temporary folders.

use super::*;
use crate::legion::Legion;
use crate::record::{DataEntry, DataKind};

fn temp_store() -> (tempfile::TempDir, Store) {
    let dir = tempfile::tempdir().expect("tempdir");
    let store = Store::open(&dir.path().join("sub").join("t.redb")).expect("open");
    (dir, store)
}

fn wheel(size: u8) -> Record {
    let mut r = Record::new(Serial(10), "parts", "Wheel");
    r.data.push(DataEntry {
        name: "wheel.glb".into(),
        kind: DataKind::Mesh,
        bytes: vec![size; 16],
    });
    r
}

fn vehicle(serial: u64, name: &str, pin: Option<u64>) -> Record {
    let mut r = Record::new(Serial(serial), "vehicles", name);
    r.references.push(Reference {
        serial: Serial(10),
        pinned: pin,
    });
    r
}

use crate::record::Reference;

#[test]
fn put_get_latest_exact_and_unchanged() {
    let (_dir, store) = temp_store();
    let o = store.put(&wheel(1)).expect("put");
    assert_eq!((o.version, o.created), (1, true));
    let o = store.put(&wheel(1)).expect("put again");
    assert_eq!(
        (o.version, o.created),
        (1, false),
        "same content: no new version"
    );
    let o = store.put(&wheel(2)).expect("put v2");
    assert_eq!((o.version, o.created), (2, true));
    let latest = store
        .get(Serial(10), Version::Latest)
        .expect("get")
        .expect("some");
    assert_eq!((latest.version, latest.data[0].bytes[0]), (2, 2));
    let v1 = store
        .get(Serial(10), Version::Exact(1))
        .expect("get")
        .expect("some");
    assert_eq!(v1.data[0].bytes[0], 1);
    assert_eq!(store.get(Serial(10), Version::Exact(3)).expect("get"), None);
    assert_eq!(store.get(Serial(11), Version::Latest).expect("get"), None);
    assert_eq!(store.versions(Serial(10)).expect("versions"), vec![1, 2]);
    let list = store.list().expect("list");
    assert_eq!(list.len(), 1);
    assert_eq!(
        (list[0].latest, list[0].versions, list[0].name.as_deref()),
        (2, 2, Some("parts/Wheel"))
    );
    // Reopening finds the same data.
    let path = store.path().to_path_buf();
    drop(store);
    let store = Store::open(&path).expect("reopen");
    assert_eq!(store.record_count().expect("count"), 2);
}

#[test]
fn references_follow_latest_unless_pinned() {
    let (_dir, store) = temp_store();
    store.put(&wheel(1)).expect("put");
    store.put(&vehicle(20, "Truck", None)).expect("truck");
    store
        .put(&vehicle(21, "Tractor", Some(1)))
        .expect("tractor");
    store.put(&wheel(2)).expect("wheel v2");
    let resolve = |from: u64| {
        let r = store
            .get(Serial(from), Version::Latest)
            .expect("get")
            .expect("some");
        let reference = r.references[0];
        let version = reference.pinned.map_or(Version::Latest, Version::Exact);
        store
            .get(reference.serial, version)
            .expect("get")
            .expect("resolves")
            .version
    };
    assert_eq!(resolve(20), 2, "unpinned follows the new wheel");
    assert_eq!(resolve(21), 1, "pinned keeps v1");
    let report = store.verify().expect("verify");
    assert_eq!(report.problems, vec![]);
    assert_eq!((report.records, report.serials), (4, 3));
}

#[test]
fn verify_reports_corrupt_records_and_dangling_references() {
    let (_dir, store) = temp_store();
    store.put(&wheel(1)).expect("put");
    store.put(&vehicle(20, "Truck", Some(5))).expect("truck");
    store.put(&vehicle(22, "Car", None)).expect("car");
    // Corrupt the wheel through redb directly: flip a body byte (checksum) of v1.
    let mut bytes = store
        .snapshot()
        .expect("snap")
        .get_bytes(Serial(10), Version::Latest)
        .expect("get")
        .expect("some");
    let last = bytes.len() - 1;
    bytes[last] ^= 0xff;
    {
        let txn = store.write_txn().expect("write");
        txn.open_table(RECORDS)
            .expect("table")
            .insert((10u64, 1u64), bytes.as_slice())
            .expect("insert");
        txn.commit().expect("commit");
    }
    // And a dangling unpinned reference: car now points at serial 99.
    let mut car = vehicle(22, "Car", None);
    car.references[0].serial = Serial(99);
    store.put(&car).expect("car v2");
    let report = store.verify().expect("verify");
    let text: Vec<String> = report.problems.iter().map(ToString::to_string).collect();
    assert_eq!(report.problems.len(), 3, "{text:#?}");
    assert!(
        matches!(
            &report.problems[0],
            Problem::Corrupt { serial: Serial(10), version: 1, error } if matches!(error.kind, crate::DecodeErrorKind::Checksum { .. })
        ),
        "{text:#?}"
    );
    assert!(report.problems.contains(&Problem::DanglingReference {
        from: Serial(20),
        from_version: 1,
        to: Serial(10),
        pinned: Version::Exact(5),
    }));
    assert!(report.problems.contains(&Problem::DanglingReference {
        from: Serial(22),
        from_version: 2,
        to: Serial(99),
        pinned: Version::Latest,
    }));
    assert!(matches!(
        store.get(Serial(10), Version::Latest),
        Err(StoreError::Corrupt { version: 1, .. })
    ));
    assert!(matches!(store.gc(), Err(StoreError::GcUnreadable(1))));
}

#[test]
fn gc_keeps_latest_and_live_pins_only() {
    let (_dir, store) = temp_store();
    for size in 1..=4 {
        store.put(&wheel(size)).expect("wheel");
    }
    // Tractor v1 pins wheel v1; tractor v2 (latest) pins wheel v2. Truck follows latest.
    store
        .put(&vehicle(21, "Tractor", Some(1)))
        .expect("tractor v1");
    store
        .put(&vehicle(21, "Tractor", Some(2)))
        .expect("tractor v2");
    store.put(&vehicle(20, "Truck", None)).expect("truck");
    let report = store.gc().expect("gc");
    let mut removed = report.removed.clone();
    removed.sort();
    assert_eq!(
        removed,
        vec![(Serial(10), 1), (Serial(10), 3), (Serial(21), 1)],
        "wheel v1 was pinned only by the dead tractor v1"
    );
    assert_eq!(report.kept, 4);
    assert_eq!(store.versions(Serial(10)).expect("v"), vec![2, 4]);
    assert_eq!(store.verify().expect("verify").problems, vec![]);
    assert_eq!(store.gc().expect("gc again").removed, vec![]);
}

#[test]
fn legion_build_from_the_boxes_channel_is_idempotent() {
    let (dir, store) = temp_store();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../channels/001-boxes/zsmpl_library");
    let legion = Legion::load_dir(&src).expect("load");
    let records = legion.records();
    let boxes = records.iter().find(|r| r.name == "Boxes").expect("Boxes");
    let box_serial = crate::legion::serial_for("zsmpl_library", "Box");
    assert!(
        boxes.references.iter().any(|r| r.serial == box_serial),
        "{:?}",
        boxes.references
    );
    assert_eq!(boxes.references.len(), 5, "Box and the four textures");
    let tex = records
        .iter()
        .find(|r| r.name == "TextureAlpha")
        .expect("tex");
    assert_eq!(tex.data[0].kind, DataKind::Texture);
    for r in &records {
        assert_eq!(Record::decode(&r.encode()).as_ref(), Ok(r));
    }
    let first = store
        .put_legion(&legion.name, &legion.header(), &records)
        .expect("build");
    assert_eq!(first.created.len(), records.len());
    let file = store.path().to_path_buf();
    let before = std::fs::read(&file).expect("read");
    let again = store
        .put_legion(&legion.name, &legion.header(), &records)
        .expect("rebuild");
    assert!(again.is_noop(), "{again:?}");
    assert_eq!(
        std::fs::read(&file).expect("read"),
        before,
        "file unchanged"
    );
    assert_eq!(store.verify().expect("verify").problems, vec![]);
    // Change one tabula: only its new version is written.
    let mut changed = records.clone();
    changed[0].data.push(DataEntry {
        name: "extra.txt".into(),
        kind: DataKind::Text,
        bytes: b"hi".to_vec(),
    });
    let third = store
        .put_legion(&legion.name, &legion.header(), &changed)
        .expect("changed");
    assert_eq!(third.created, vec![(changed[0].serial, 2)]);
    assert_eq!(third.unchanged, records.len() - 1);
    assert_eq!(
        store.legion_header("zsmpl_library").expect("h").as_deref(),
        Some(legion.header().as_str())
    );
    assert_eq!(
        store.legions().expect("l")["zsmpl_library"].len(),
        records.len()
    );
    // Across processes: a read-only open never writes the file, even on close.
    drop(store);
    let before = std::fs::read(&file).expect("read");
    let ro = Store::open_read_only(&file).expect("read-only");
    assert!(
        ro.legion_unchanged(&legion.name, &legion.header(), &changed)
            .expect("check")
    );
    assert!(
        !ro.legion_unchanged(&legion.name, &legion.header(), &records)
            .expect("check")
    );
    assert!(matches!(ro.put(&records[0]), Err(StoreError::ReadOnly(_))));
    assert_eq!(ro.verify().expect("verify").problems, vec![]);
    drop(ro);
    assert_eq!(
        std::fs::read(&file).expect("read"),
        before,
        "read-only open wrote nothing"
    );
    drop(dir);
}
