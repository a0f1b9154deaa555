//! Generation driven by the Nucleus: tabulae declare content and levels, `_detail_` is called when
//! the affordable level changes as the ultranaut (the camera) moves, statistics from the time base
//! shrink and restore the budget, and a world whose levels hold runs no code.

use ermes::{FrameStats, SgMessage, Tick};
use nucleus::generation::CostVector;
use nucleus::{Nucleus, NucleusLimits};

use super::{channel, sg};

/// A tower 5 m in radius with three levels; `_detail_` shows the group of the level it got.
const TOWER: &str = include_str!("../../../tests/fixtures/Tower.c");

/// The avatar: a camera at x = EYE_X (or flying along +x at SPEED m/s when it has a tick handler),
/// and three towers at 40 m, 1 km and 9 km.
fn root(flying: bool) -> String {
    let tick = if flying {
        "void _tick_(f64 t) { ALI_SgCamera(cam, t * 100.0, 0, 2, t * 100.0 + 1.0, 0, 2, 60.0); }"
    } else {
        ""
    };
    format!(
        r#"
#include "ali.h"
#include "lib.h"
u32 cam;
void _new_() {{
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, 0, 2, 1, 0, 2, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Tower, true, 40, 0, 0);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Tower, true, 1000, 0, 0);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Tower, true, 9000, 0, 0);
}}
{tick}
"#
    )
}

fn start_with(name: &str, flying: bool, limits: NucleusLimits) -> Nucleus {
    let root = root(flying);
    let ch = channel(name, &[("Root.c", root.as_str()), ("Tower.c", TOWER)]);
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, limits);
    n.start(serial).expect("start");
    n
}

fn levels(n: &Nucleus) -> Vec<Option<i32>> {
    (1..=3).map(|i| n.detail().level_of(i)).collect()
}

fn tick(n: &mut Nucleus, frame: u64, time_s: f64) {
    n.tick(Tick { frame, time_s }).expect("tick");
}

fn visibility_changes(msgs: &[SgMessage]) -> usize {
    msgs.iter()
        .filter(|m| matches!(m, SgMessage::SetSgNodeVisible { .. }))
        .count()
}

#[test]
fn levels_follow_the_ultranaut_and_detail_runs_only_on_change() {
    let mut n = start_with("detail-fly", true, NucleusLimits::default());
    // From the origin: 5/40 = 0.125 (level 2), 5/1000 = 0.005 (level 0), 5/9000 = 0.00056 (level 0).
    assert_eq!(levels(&n), [Some(2), Some(0), Some(0)]);
    let start_msgs = sg(&mut n);
    assert!(visibility_changes(&start_msgs) >= 3 * 3 + 3);
    // Fly to x = 960 m (t = 9.6 s): the second tower is 40 m away (0.125: level 2), the first is
    // 920 m behind (0.0054: level 0). Detail drops at once but rises only after the hysteresis'
    // 4 updates (no flicker at boundaries).
    tick(&mut n, 1, 9.6);
    assert_eq!(levels(&n), [Some(0), Some(0), Some(0)]);
    assert_eq!(visibility_changes(&sg(&mut n)), 2);
    for frame in 2..=3 {
        tick(&mut n, frame, 9.6);
        assert_eq!(levels(&n), [Some(0), Some(0), Some(0)]);
    }
    tick(&mut n, 4, 9.6);
    assert_eq!(levels(&n), [Some(0), Some(2), Some(0)]);
    assert_eq!(visibility_changes(&sg(&mut n)), 2);
    // A small move changes no level: the towers run no code (only the avatar's tick does).
    let before = n.instructions_executed();
    tick(&mut n, 5, 9.61);
    let avatar_only = n.instructions_executed() - before;
    assert_eq!(visibility_changes(&sg(&mut n)), 0);
    let before = n.instructions_executed();
    tick(&mut n, 6, 9.62);
    assert_eq!(n.instructions_executed() - before, avatar_only);
}

#[test]
fn slow_periods_shrink_the_budget_and_fast_ones_restore_it() {
    let limits = NucleusLimits {
        generation_budget: Some(CostVector::new(10_000, u64::MAX / 4, u64::MAX / 4, 8)),
        ..NucleusLimits::default()
    };
    let period = limits.period_s;
    let mut n = start_with("detail-budget", false, limits);
    assert_eq!(levels(&n), [Some(2), Some(0), Some(0)]);
    let slow = FrameStats {
        create_s: 0.001,
        render_s: 3.0 * period,
        ..FrameStats::default()
    };
    let mut frame = 0;
    // Overruns: the scale halves each period; the near tower can no longer afford 8000 triangles.
    for _ in 0..2 {
        n.post_stats(FrameStats { frame, ..slow }).expect("stats");
        frame += 1;
        tick(&mut n, frame, 0.0);
        let (budget, spent) = n.detail().spent();
        assert!(spent.fits(&budget), "{spent} over {budget}");
    }
    assert!(n.detail().scale() <= 0.25 + 1e-12);
    assert_eq!(levels(&n)[0], Some(1));
    // Fast periods: the scale grows back by steps, and the level returns.
    let fast = FrameStats {
        create_s: 0.001,
        render_s: 0.1 * period,
        ..FrameStats::default()
    };
    let mut ticks = 0;
    while levels(&n)[0] != Some(2) && ticks < 100 {
        n.post_stats(FrameStats { frame, ..fast }).expect("stats");
        frame += 1;
        tick(&mut n, frame, 0.0);
        ticks += 1;
    }
    assert_eq!(levels(&n)[0], Some(2));
    // 0.25 + k * 0.05 >= 0.8 (8012 of 10 000 triangles): at least 11 steps, and hysteresis adds
    // a few updates before the level rises.
    assert!((11..40).contains(&ticks), "{ticks} fast periods");
}

#[test]
fn a_still_world_with_levels_runs_no_code_on_ticks() {
    let mut n = start_with("detail-idle", false, NucleusLimits::default());
    sg(&mut n);
    let before = n.instructions_executed();
    for frame in 0..50 {
        tick(&mut n, frame, frame as f64 * 0.02);
    }
    assert_eq!(n.instructions_executed(), before);
    assert!(sg(&mut n).is_empty());
}

#[test]
fn bad_levels_stop_the_tabula_with_a_clear_error() {
    let bad = r#"
#include "ali.h"
void _new_() {
    ALI_CellulaContent(1.0, 1.0, 0.0);
    ALI_CellulaLevel(0.1, 100, 0, 0);
    ALI_CellulaLevel(0.2, 50, 0, 0);
}
"#;
    let ch = channel("detail-bad", &[("Root.c", bad)]);
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, NucleusLimits::default());
    let err = n.start(serial).expect_err("decreasing cost").to_string();
    assert!(err.contains("ALI_CellulaLevel"), "{err}");
    assert!(err.contains("level costs must not decrease"), "{err}");
    assert!(err.contains("lib/Root"), "{err}");
}

#[test]
fn an_orbiting_cellula_carries_its_children_and_the_ultranaut() {
    // The sun's root; the earth on a Kepler orbit (a = 1.496e11 m, e = 0.0167, one year); a 1 cm
    // brick on its surface, which keeps the camera 1 m away and has three levels.
    let root = r#"
#include "ali.h"
#include "lib.h"
void _new_() { ALI_InstanceTranslatedCellula(UM_TAB_lib_Earth, false, 1.496e11, 0, 0); }
"#;
    let earth = r#"
#include "ali.h"
#include "lib.h"
void _new_() {
    ALI_CellulaOrbit(1.496e11, 0.0167, 31557600.0, 0.0, 0, 0, 0, 1);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Brick, false, 6.371e6, 0, 0);
}
"#;
    let brick = r#"
#include "ali.h"
u32 cam;
void _new_() {
    ALI_CellulaContent(0.01, 1.0, 0.0001);
    ALI_CellulaLevel(0.0001, 12, 0, 0);
    ALI_CellulaLevel(0.001, 100, 0, 0);
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 1.0, 0, 0, 0, 0, 0, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
}
void _tick_(f64 t) {
    ALI_SgCamera(cam, 1.0, 0, 0, 0, 0, 0, 60.0);
    ALI_SgInitialize(cam);
}
"#;
    let ch = channel(
        "detail-orbit",
        &[("Root.c", root), ("Earth.c", earth), ("Brick.c", brick)],
    );
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, NucleusLimits::default());
    n.start(serial).expect("start");
    sg(&mut n);
    let orbit = nucleus::cellula::Motion::Elliptical {
        semi_major: 1.496e11,
        eccentricity: 0.0167,
        period: 31_557_600.0,
        phase: 0.0,
        orientation: glam::DQuat::IDENTITY,
    };
    for (frame, t) in [(1u64, 0.0), (2, 86_400.0), (3, 91.0 * 86_400.0)] {
        tick(&mut n, frame, t);
        let msgs = sg(&mut n);
        let earth_at = orbit.position(t);
        // The earth's cellula group moved to the orbit's position at t (in f64, exactly).
        let moved = msgs.iter().any(|m| match m.set_desc() {
            Some(ermes::SgNodeDesc::Group { transform }) => {
                transform.translation == earth_at.to_array()
            }
            _ => false,
        });
        assert!(
            moved,
            "t = {t}: the earth's group did not move to {earth_at}"
        );
        // The brick's camera, set in its own frame, is 1 m off the brick wherever the earth is.
        let eye = msgs
            .iter()
            .find_map(|m| match m.set_desc() {
                Some(ermes::SgNodeDesc::Camera(c)) => Some(c.eye),
                _ => None,
            })
            .expect("camera");
        let want = [earth_at.x + 6.371e6 + 1.0, earth_at.y, earth_at.z];
        for (a, b) in eye.iter().zip(want) {
            assert!((a - b).abs() < 1e-4, "t = {t}: eye {eye:?}, want {want:?}");
        }
        // Seen from 1 m, the brick keeps its top level while the earth travels (path-relative).
        assert_eq!(n.detail().level_of(2), Some(1), "t = {t}");
    }
    // At perihelion (t = 0) the earth is a(1 - e) from the sun.
    assert!((orbit.position(0.0).length() - 1.496e11 * (1.0 - 0.0167)).abs() < 1.0);
}

#[test]
fn period_handlers_run_when_time_crosses_a_boundary_either_way() {
    // An era tabula: content 1 from 10 s, 2 from 20 s; `_period_` shows the era's group.
    let era = r#"
#include "ali.h"
u32 shown[3];
void _new_() {
    int i;
    ALI_CellulaPeriod(10.0, 1);
    ALI_CellulaPeriod(20.0, 2);
    for (i = 0; i < 3; i++) {
        shown[i] = ALI_SgCreateNode(UM_SG_GROUP);
        ALI_SgInitialize(shown[i]);
        ALI_SgAttach(shown[i], UM_SG_CELLULA);
        ALI_SgSetVisible(shown[i], i == 0);
    }
}
void _period_(u32 tag) {
    int i;
    for (i = 0; i < 3; i++) ALI_SgSetVisible(shown[i], i == tag);
}
"#;
    let bad = "#include \"ali.h\"\nvoid _new_() { ALI_CellulaPeriod(5.0, 1); ALI_CellulaPeriod(5.0, 2); }\n";
    let ch = channel("detail-periods", &[("Root.c", era)]);
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let mut n = Nucleus::new(ch.tabularium, NucleusLimits::default());
    n.start(serial).expect("start");
    sg(&mut n);
    // Which group is shown after each tick (None: no visibility change at all).
    let step = |n: &mut Nucleus, frame: u64, t: f64| -> Option<Vec<bool>> {
        let before = n.instructions_executed();
        tick(n, frame, t);
        let msgs = sg(n);
        let vis: Vec<bool> = msgs
            .iter()
            .filter_map(|m| match m {
                SgMessage::SetSgNodeVisible { visible, .. } => Some(*visible),
                _ => None,
            })
            .collect();
        if vis.is_empty() {
            assert_eq!(n.instructions_executed(), before, "code ran at t = {t}");
            None
        } else {
            Some(vis)
        }
    };
    assert_eq!(step(&mut n, 1, 5.0), None);
    assert_eq!(step(&mut n, 2, 15.0), Some(vec![false, true, false]));
    assert_eq!(step(&mut n, 3, 16.0), None);
    // Across both boundaries at once: one call, with the latest era.
    assert_eq!(step(&mut n, 4, 25.0), Some(vec![false, false, true]));
    // Backwards in time (a replayed scrub): the earlier era again.
    assert_eq!(step(&mut n, 5, 12.0), Some(vec![false, true, false]));
    assert_eq!(step(&mut n, 6, 1.0), Some(vec![true, false, false]));
    let ch = channel("detail-periods-bad", &[("Root.c", bad)]);
    let serial = ch.tabularium.by_name(&ch.config.root).expect("root").serial;
    let err = Nucleus::new(ch.tabularium, NucleusLimits::default())
        .start(serial)
        .expect_err("non-increasing starts")
        .to_string();
    assert!(
        err.contains("ALI_CellulaPeriod") && err.contains("must increase"),
        "{err}"
    );
}
