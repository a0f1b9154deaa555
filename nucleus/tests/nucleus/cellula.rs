//! Cellulae: equations of motion against analytic values (Kepler perihelion/aphelion, period closure,
//! the area law), time periods, enclosing radii, path-relative transforms and rejection of bad input.

use std::f64::consts::{PI, TAU};

use glam::{DQuat, DVec3};
use nucleus::cellula::{
    CellulaError, CellulaId, CellulaSpec, CellulaTree, ContentTag, Motion, Spin, UltranautPath,
    relative_transform, solve_kepler,
};

fn ellipse(e: f64) -> Motion {
    Motion::Elliptical {
        semi_major: 1.5e11,
        eccentricity: e,
        period: 1000.0,
        phase: 0.0,
        orientation: DQuat::from_rotation_z(0.3) * DQuat::from_rotation_x(0.2),
    }
}

#[test]
fn kepler_orbit_matches_perihelion_aphelion_and_closes() {
    for &e in &[0.0, 0.0167, 0.5, 0.9, 0.99] {
        let m = ellipse(e);
        let a = 1.5e11;
        let peri = m.position(0.0);
        let apo = m.position(500.0);
        let rel = |x: f64, y: f64| ((x - y) / y).abs();
        assert!(
            rel(peri.length(), a * (1.0 - e)) < 1e-12,
            "e={e} perihelion {peri}"
        );
        assert!(
            rel(apo.length(), a * (1.0 + e)) < 1e-12,
            "e={e} aphelion {apo}"
        );
        // Perihelion and aphelion are opposite through the focus.
        if e > 0.0 {
            assert!(peri.normalize().dot(apo.normalize()) < -1.0 + 1e-12);
        }
        for i in 0..50 {
            let t = 13.7 * f64::from(i);
            let d = (m.position(t) - m.position(t + 1000.0)).length();
            assert!(
                d < 1e-4 * a * 1e-6,
                "e={e}: orbit does not close at t={t}: {d} m"
            );
        }
        // Kepler's equation holds for the solved anomaly.
        for i in 0..100 {
            let mean = TAU * f64::from(i) / 100.0;
            let ea = solve_kepler(mean, e);
            let r = ea - e * ea.sin() - mean;
            let r = (r + PI).rem_euclid(TAU) - PI;
            assert!(r.abs() < 1e-12, "e={e} M={mean}: residual {r}");
        }
    }
}

/// Swept area between `t0` and `t1`, by fine triangles from the focus.
fn swept(m: &Motion, t0: f64, t1: f64) -> f64 {
    let n = 20_000;
    let mut area = 0.0;
    let mut p = m.position(t0);
    for i in 1..=n {
        let q = m.position(t0 + (t1 - t0) * f64::from(i) / f64::from(n));
        area += 0.5 * p.cross(q).length();
        p = q;
    }
    area
}

#[test]
fn kepler_orbit_sweeps_equal_areas_in_equal_times() {
    for &e in &[0.3, 0.9, 0.99] {
        let m = ellipse(e);
        let a = 1.5e11;
        let b = a * (1.0 - e * e).sqrt();
        let per_second = PI * a * b / 1000.0;
        for &t0 in &[-5.0, 120.0, 495.0, 700.0] {
            let area = swept(&m, t0, t0 + 10.0);
            let err = (area / (10.0 * per_second) - 1.0).abs();
            assert!(err < 1e-5, "e={e} t0={t0}: area off by {err}");
        }
    }
}

#[test]
fn circular_and_linear_motion() {
    let c = Motion::Circular {
        radius: 2.0,
        period: 8.0,
        phase: 0.0,
        axis: DVec3::new(0.0, 0.0, 3.0),
    };
    for i in 0..16 {
        let t = f64::from(i) * 0.5;
        let p = c.position(t);
        assert!((p.length() - 2.0).abs() < 1e-12);
        assert!(p.z.abs() < 1e-12);
        // A quarter turn per 2 s, counter-clockwise about +Z.
        let q = c.position(t + 2.0);
        assert!((p.cross(q).normalize() - DVec3::Z).length() < 1e-9);
        assert!(p.dot(q).abs() < 1e-9);
    }
    let l = Motion::Linear {
        start: DVec3::new(1.0, 2.0, 3.0),
        velocity: DVec3::new(0.5, 0.0, -1.0),
    };
    assert_eq!(l.position(4.0), DVec3::new(3.0, 2.0, -1.0));
}

#[test]
fn periods_say_which_cellulae_differ_and_where() {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("earth", DVec3::ZERO, 6.4e6)).expect("tree");
    let alps = tree
        .add_child(
            tree.root(),
            CellulaSpec::fixed("alps", DVec3::new(4e6, 0.0, 4.8e6), 4e5),
        )
        .expect("alps");
    let village = tree
        .add_child(
            alps,
            CellulaSpec::fixed("village", DVec3::new(1e3, 2e3, 0.0), 500.0),
        )
        .expect("village");
    let sea = tree
        .add_child(
            tree.root(),
            CellulaSpec::fixed("sea", DVec3::new(-6e6, 0.0, 0.0), 1e6),
        )
        .expect("sea");
    tree.set_periods(
        tree.root(),
        vec![(-4.5e9, ContentTag(1)), (-2.5e9, ContentTag(2))],
    )
    .expect("periods");
    tree.set_periods(
        village,
        vec![
            (-3000.0, ContentTag(10)),
            (1200.0, ContentTag(11)),
            (1900.0, ContentTag(12)),
        ],
    )
    .expect("periods");
    tree.set_periods(sea, vec![(-1e6, ContentTag(20))])
        .expect("periods");
    assert_eq!(tree.node(village).content_at(1500.0), Some(ContentTag(11)));
    assert_eq!(tree.node(village).content_at(-5000.0), None);

    let changes = tree
        .period_changes(tree.root(), 1000.0, 2000.0)
        .expect("query");
    assert_eq!(changes.len(), 1);
    let c = &changes[0];
    assert_eq!(c.cellula, village);
    assert_eq!(
        (c.before, c.after),
        (Some(ContentTag(10)), Some(ContentTag(12)))
    );
    assert_eq!(c.boundaries.len(), 2);
    assert_eq!(c.centre, DVec3::new(4e6 + 1e3, 2e3, 4.8e6));
    // Asked from the alps, the village is where it is in the alps' frame.
    let from_alps = tree.period_changes(alps, 2000.0, 1000.0).expect("query");
    assert_eq!(from_alps[0].centre, DVec3::new(1e3, 2e3, 0.0));
    // Over geological time the earth and the sea differ too; before any of it nothing changes.
    let geo = tree.period_changes(tree.root(), -4e9, 0.0).expect("query");
    let ids: Vec<CellulaId> = geo.iter().map(|c| c.cellula).collect();
    assert_eq!(ids, vec![tree.root(), village, sea]);
    assert!(
        tree.period_changes(tree.root(), -9e9, -8e9)
            .expect("query")
            .is_empty()
    );
    // Unsorted periods and NaN times are refused.
    assert!(
        tree.set_periods(sea, vec![(5.0, ContentTag(1)), (5.0, ContentTag(2))])
            .is_err()
    );
    assert!(
        tree.set_periods(sea, vec![(f64::NAN, ContentTag(1))])
            .is_err()
    );
    assert!(tree.period_changes(tree.root(), f64::NAN, 1.0).is_err());
}

#[test]
fn radii_enclose_children_and_bad_input_is_refused() {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("sun", DVec3::ZERO, 7e8)).expect("tree");
    let planet = tree
        .add_child(
            tree.root(),
            CellulaSpec {
                motion: ellipse(0.5),
                ..CellulaSpec::fixed("planet", DVec3::ZERO, 6e6)
            },
        )
        .expect("planet");
    tree.add_child(
        planet,
        CellulaSpec::fixed("moon", DVec3::new(3.8e8, 0.0, 0.0), 1.7e6),
    )
    .expect("moon");
    tree.update_radii(0.0).expect("radii");
    assert_eq!(tree.node(planet).radius(), 3.8e8 + 1.7e6);
    assert_eq!(
        tree.node(tree.root()).radius(),
        1.5e11 * 1.5 + 3.8e8 + 1.7e6
    );

    let nan = CellulaSpec::fixed("bad", DVec3::new(f64::NAN, 0.0, 0.0), 1.0);
    match tree.add_child(planet, nan) {
        Err(CellulaError::Invalid { name, .. }) => assert_eq!(name, "bad"),
        other => panic!("NaN position accepted: {other:?}"),
    }
    let inf = CellulaSpec::fixed("inf", DVec3::ZERO, f64::INFINITY);
    assert!(matches!(
        tree.add_child(planet, inf),
        Err(CellulaError::Invalid { .. })
    ));
    let hyperbolic = CellulaSpec {
        motion: ellipse(1.2),
        ..CellulaSpec::fixed("comet", DVec3::ZERO, 1.0)
    };
    assert!(tree.add_child(planet, hyperbolic).is_err());
    // Radii that overflow are reported with the cellula's name, never stored as inf.
    let far = tree
        .add_child(
            planet,
            CellulaSpec::fixed("far", DVec3::new(1.7e308, 0.0, 0.0), 1.7e308),
        )
        .expect("far");
    match tree.update_radii(0.0) {
        Err(CellulaError::RadiusOverflow { cellula, name }) => {
            assert_eq!((cellula, name.as_str()), (planet, "planet"));
        }
        other => panic!("overflow not reported: {other:?}"),
    }
    assert!(tree.node(planet).radius().is_finite());
    let _ = far;
    assert!(UltranautPath::to_leaf(&tree, planet, DVec3::splat(f64::NAN)).is_err());
    assert!(UltranautPath::to_leaf(&tree, CellulaId(999), DVec3::ZERO).is_err());
    assert!(UltranautPath::new(&tree, vec![planet], DVec3::ZERO).is_err());
    let mut p = UltranautPath::to_leaf(&tree, planet, DVec3::ZERO).expect("path");
    assert!(p.set_offset(DVec3::new(0.0, f64::INFINITY, 0.0)).is_err());
    assert!(relative_transform(&tree, f64::NAN, planet, tree.root()).is_err());
}

#[test]
fn relative_transforms_compose_through_the_common_ancestor() {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 1e9)).expect("tree");
    let a = tree
        .add_child(
            tree.root(),
            CellulaSpec {
                motion: Motion::Circular {
                    radius: 1e6,
                    period: 100.0,
                    phase: 0.2,
                    axis: DVec3::Y,
                },
                orientation: DQuat::from_rotation_y(0.4),
                spin: Some(Spin {
                    axis: DVec3::X,
                    period: 30.0,
                }),
                ..CellulaSpec::fixed("a", DVec3::ZERO, 10.0)
            },
        )
        .expect("a");
    let a1 = tree
        .add_child(
            a,
            CellulaSpec {
                orientation: DQuat::from_rotation_z(1.0),
                ..CellulaSpec::fixed("a1", DVec3::new(3.0, 4.0, 5.0), 1.0)
            },
        )
        .expect("a1");
    let b = tree
        .add_child(
            tree.root(),
            CellulaSpec::fixed("b", DVec3::new(-2e6, 0.0, 7.0), 10.0),
        )
        .expect("b");
    let b1 = tree
        .add_child(
            b,
            CellulaSpec {
                orientation: DQuat::from_rotation_x(-0.5),
                ..CellulaSpec::fixed("b1", DVec3::new(0.0, 1.0, 0.0), 1.0)
            },
        )
        .expect("b1");
    for &t in &[0.0, 7.5, 123.0] {
        let ab = relative_transform(&tree, t, a1, b1).expect("ab");
        let ba = relative_transform(&tree, t, b1, a1).expect("ba");
        let id = ab * ba;
        assert!((id.translation).length() < 1e-6, "{id:?}");
        let d = id.matrix3 - glam::DMat3::IDENTITY;
        assert!(
            d.x_axis
                .abs()
                .max_element()
                .max(d.y_axis.abs().max_element())
                .max(d.z_axis.abs().max_element())
                < 1e-12
        );
        // A point of b1 seen from a1 equals walking through the root explicitly.
        let p = DVec3::new(0.3, -0.2, 0.1);
        let through_root = {
            let na = tree.node(a);
            let n1 = tree.node(a1);
            let w = tree.node(b).to_parent(t, tree.node(b1).to_parent(t, p));
            n1.from_parent(t, na.from_parent(t, w))
        };
        assert!((ab.transform_point3(p) - through_root).length() < 1e-6);
        assert_eq!(
            relative_transform(&tree, t, a1, a1)
                .expect("self")
                .translation,
            DVec3::ZERO
        );
    }
    let path = UltranautPath::to_leaf(&tree, a1, DVec3::X).expect("path");
    assert_eq!(path.cellulae(), &[tree.root(), a, a1]);
    let pos = path.positions(&tree, 1.0).expect("positions");
    assert_eq!(pos[2], DVec3::X);
    assert!((tree.node(a1).to_parent(1.0, DVec3::X) - pos[1]).length() < 1e-12);
}
