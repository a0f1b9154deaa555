//! Two-pass generation: budgets are never exceeded (many random trees and budgets), priority is
//! respected, a zero budget generates nothing, bad input is refused, hysteresis stops flicker, and the
//! incremental update computes what a full pass computes.

use glam::DVec3;
use nucleus::cellula::{CellulaId, CellulaSpec, CellulaTree, Motion, UltranautPath};
use nucleus::generation::{
    Content, CostVector, DetailLevel, GenerationError, Generator, GpuLimits, Hysteresis,
    MachineProbe, Resource, probe::parse_meminfo_total,
};

/// xorshift64* — a tiny seeded RNG.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn vec(&mut self, scale: f64) -> DVec3 {
        DVec3::new(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        ) * scale
    }
}

fn levels(rng: &mut Rng) -> Vec<DetailLevel> {
    let n = rng.below(4) as usize;
    let mut cost = CostVector::ZERO;
    let mut score = rng.range(0.0, 0.02);
    (0..n)
        .map(|_| {
            for r in Resource::ALL {
                let add = rng.below(1000);
                cost.set(r, cost.get(r) + add);
            }
            score += rng.range(0.0, 0.2);
            DetailLevel {
                min_score: score,
                cost,
            }
        })
        .collect()
}

/// A random tree of about `n` cellulae, some moving, with random content.
fn random_world(rng: &mut Rng, n: usize) -> (CellulaTree, Vec<Content>) {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 1e4)).expect("root");
    let mut scale = vec![1e4];
    for i in 1..n {
        let p = rng.below(i as u64) as usize;
        let s = scale[p] * rng.range(0.05, 0.5);
        let mut spec = CellulaSpec::fixed(&format!("c{i}"), rng.vec(scale[p]), s * 0.3);
        if rng.below(10) == 0 {
            spec.motion = Motion::Circular {
                radius: scale[p] * rng.range(0.1, 0.9),
                period: rng.range(5.0, 50.0),
                phase: rng.range(0.0, 6.0),
                axis: rng.vec(1.0) + DVec3::Z * 0.1,
            };
        }
        tree.add_child(CellulaId(p as u32), spec).expect("child");
        scale.push(s);
    }
    tree.update_radii(0.0).expect("radii");
    let content = (0..n)
        .map(|_| Content {
            importance: if rng.below(8) == 0 {
                0.0
            } else {
                rng.range(0.1, 3.0)
            },
            min_score: rng.range(0.0, 0.05),
            levels: levels(rng),
        })
        .collect();
    (tree, content)
}

fn random_budget(rng: &mut Rng) -> CostVector {
    let mut b = CostVector::ZERO;
    for r in Resource::ALL {
        b.set(
            r,
            if rng.below(6) == 0 {
                0
            } else {
                rng.below(40_000)
            },
        );
    }
    b
}

/// Checks the allocation invariants of every cellula and returns the total spent.
fn check_budget(g: &Generator, tree: &CellulaTree) -> CostVector {
    let states = g.states();
    for (id, c) in tree.iter() {
        let s = &states[id.index()];
        if !s.instanced {
            assert!(s.received.is_zero() && s.spent.is_zero() && s.level.is_none());
            continue;
        }
        let mut out = s.spent.add(&s.spare);
        for &k in c.children() {
            out.add_assign(&states[k.index()].received);
        }
        assert!(
            out.fits(&s.received),
            "{id}: hands out {out} of {}",
            s.received
        );
    }
    let total = g.total_spent();
    assert!(total.fits(&g.budget()), "spent {total} of {}", g.budget());
    total
}

#[test]
fn budget_is_never_exceeded() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut generated = 0;
    for _ in 0..150 {
        let n = 1 + rng.below(300) as usize;
        let (tree, content) = random_world(&mut rng, n);
        let budget = random_budget(&mut rng);
        let mut g = Generator::new(&tree, &content, budget, Hysteresis::default()).expect("gen");
        let leaf = CellulaId(rng.below(n as u64) as u32);
        let mut me = UltranautPath::to_leaf(&tree, leaf, rng.vec(10.0)).expect("path");
        g.full(&tree, 0.0, &me).expect("full");
        check_budget(&g, &tree);
        for tick in 1..20 {
            me.set_offset(rng.vec(3000.0)).expect("offset");
            if tick % 7 == 0 {
                g.set_budget(random_budget(&mut rng));
            }
            g.update(&tree, f64::from(tick) * 0.37, &me)
                .expect("update");
            let total = check_budget(&g, &tree);
            if !total.is_zero() {
                generated += 1;
            }
        }
    }
    assert!(
        generated > 1000,
        "only {generated} non-empty results: the test tests nothing"
    );
}

/// A parent with many identical children at various distances and importances.
fn siblings(rng: &mut Rng, n: usize) -> (CellulaTree, Vec<Content>, Vec<(f64, f64)>) {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 1e5)).expect("root");
    let lv = vec![
        DetailLevel {
            min_score: 0.001,
            cost: CostVector::new(100, 1000, 10, 0),
        },
        DetailLevel {
            min_score: 0.01,
            cost: CostVector::new(1000, 8000, 50, 1),
        },
        DetailLevel {
            min_score: 0.05,
            cost: CostVector::new(9000, 30000, 100, 2),
        },
    ];
    let mut content = vec![Content {
        importance: 1.0,
        min_score: 0.0,
        levels: vec![],
    }];
    let mut props = vec![(0.0, 0.0)];
    for i in 0..n {
        let dist = rng.range(20.0, 5000.0);
        let imp = [0.5, 1.0, 2.0][rng.below(3) as usize];
        let dir = rng.vec(1.0).normalize_or(DVec3::X);
        tree.add_child(
            tree.root(),
            CellulaSpec::fixed(&format!("s{i}"), dir * dist, 5.0),
        )
        .expect("child");
        content.push(Content {
            importance: imp,
            min_score: 0.001,
            levels: lv.clone(),
        });
        props.push((imp, dist));
    }
    tree.update_radii(0.0).expect("radii");
    (tree, content, props)
}

#[test]
fn nearer_or_more_important_never_gets_less() {
    let mut rng = Rng(42);
    for _ in 0..100 {
        let n = 2 + rng.below(40) as usize;
        let (tree, content, props) = siblings(&mut rng, n);
        let budget = random_budget(&mut rng);
        let mut g = Generator::new(&tree, &content, budget, Hysteresis::default()).expect("gen");
        let me = UltranautPath::to_leaf(&tree, tree.root(), DVec3::ZERO).expect("path");
        g.full(&tree, 0.0, &me).expect("full");
        let states = g.states();
        for (i, (&(ii, di), a)) in props.iter().zip(&states).enumerate().skip(1) {
            for (j, (&(ij, dj), b)) in props.iter().zip(&states).enumerate().skip(1) {
                if ii >= ij && di <= dj && (ii, di) != (ij, dj) {
                    assert!(
                        b.received.fits(&a.received),
                        "{i} got {} < {j}'s {}",
                        a.received,
                        b.received
                    );
                    assert!(a.level.map_or(-1, i32::from) >= b.level.map_or(-1, i32::from));
                }
            }
        }
    }
}

#[test]
fn zero_budget_generates_nothing() {
    let mut rng = Rng(7);
    for n in [1, 2, 50, 500] {
        let (tree, content) = random_world(&mut rng, n);
        let mut g =
            Generator::new(&tree, &content, CostVector::ZERO, Hysteresis::default()).expect("gen");
        let me = UltranautPath::to_leaf(&tree, tree.root(), DVec3::ZERO).expect("path");
        g.full(&tree, 0.0, &me).expect("full");
        g.update(&tree, 1.0, &me).expect("update");
        assert!(g.total_spent().is_zero());
        // Only content whose level 0 is free can appear; with every level costing something, nothing.
        for (id, s) in g.states().iter().enumerate() {
            if let Some(l) = s.level {
                let c = &content[id].levels[usize::from(l)];
                assert!(
                    c.cost.is_zero(),
                    "cellula {id} generated level {l} for free"
                );
            }
        }
    }
    // A lone root with no content at all.
    let tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 0.0)).expect("root");
    let mut g = Generator::new(
        &tree,
        &[Content::default()],
        CostVector::ZERO,
        Hysteresis::default(),
    )
    .expect("gen");
    let me = UltranautPath::to_leaf(&tree, tree.root(), DVec3::ZERO).expect("path");
    let stats = g.full(&tree, 0.0, &me).expect("full");
    assert_eq!(stats.instanced, 1);
    assert_eq!(g.level(tree.root()), None);
}

#[test]
fn nan_input_is_refused() {
    let mut rng = Rng(99);
    let (tree, content) = random_world(&mut rng, 20);
    let mut g =
        Generator::new(&tree, &content, CostVector::MAX, Hysteresis::default()).expect("gen");
    assert!(UltranautPath::to_leaf(&tree, CellulaId(3), DVec3::new(f64::NAN, 0.0, 0.0)).is_err());
    let mut me = UltranautPath::to_leaf(&tree, CellulaId(3), DVec3::ZERO).expect("path");
    assert!(me.set_offset(DVec3::splat(f64::NEG_INFINITY)).is_err());
    assert!(matches!(
        g.full(&tree, f64::NAN, &me),
        Err(GenerationError::NonFiniteTime(_))
    ));
    g.full(&tree, 0.0, &me).expect("full");
    assert!(matches!(
        g.update(&tree, f64::INFINITY, &me),
        Err(GenerationError::NonFiniteTime(_))
    ));
    // An offset far enough to overflow is reported, not propagated.
    me.set_offset(DVec3::splat(1.7e308)).expect("finite offset");
    let far = g.update(&tree, 1.0, &me);
    assert!(far.is_err() || g.total_spent().fits(&CostVector::MAX));
    let mut bad = content.clone();
    bad[5].importance = f64::NAN;
    assert!(matches!(
        Generator::new(&tree, &bad, CostVector::MAX, Hysteresis::default()),
        Err(GenerationError::InvalidContent {
            cellula: CellulaId(5),
            ..
        })
    ));
    bad[5].importance = 1.0;
    bad[5].levels = vec![DetailLevel {
        min_score: f64::INFINITY,
        cost: CostVector::ZERO,
    }];
    assert!(Generator::new(&tree, &bad, CostVector::MAX, Hysteresis::default()).is_err());
    assert!(Generator::new(&tree, &content[..3], CostVector::MAX, Hysteresis::default()).is_err());
}

fn one_child(h: Hysteresis) -> (CellulaTree, Generator) {
    let mut tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 1e4)).expect("root");
    tree.add_child(
        tree.root(),
        CellulaSpec::fixed("tower", DVec3::new(100.0, 0.0, 0.0), 10.0),
    )
    .expect("tower");
    tree.update_radii(0.0).expect("radii");
    let content = vec![
        Content {
            importance: 1.0,
            min_score: 0.0,
            levels: vec![],
        },
        Content {
            importance: 1.0,
            min_score: 0.001,
            levels: vec![
                DetailLevel {
                    min_score: 0.001,
                    cost: CostVector::new(10, 0, 0, 0),
                },
                // Level 1 from 10 m / 200 m.
                DetailLevel {
                    min_score: 0.05,
                    cost: CostVector::new(1000, 0, 0, 0),
                },
            ],
        },
    ];
    let g = Generator::new(&tree, &content, CostVector::MAX, h).expect("gen");
    (tree, g)
}

/// Counts level changes of the tower as the ultranaut oscillates across the level-1 boundary.
fn flicker(h: Hysteresis) -> usize {
    let (tree, mut g) = one_child(h);
    let tower = CellulaId(1);
    let mut me =
        UltranautPath::to_leaf(&tree, tree.root(), DVec3::new(-99.0, 0.0, 0.0)).expect("p");
    g.full(&tree, 0.0, &me).expect("full");
    let mut last = g.level(tower);
    let mut changes = 0;
    for tick in 0..60 {
        // 199.5 m and 200.5 m from the tower: either side of the 200 m boundary.
        let x = if tick % 2 == 0 { -100.5 } else { -99.5 };
        me.set_offset(DVec3::new(x, 0.0, 0.0)).expect("offset");
        g.update(&tree, 0.0, &me).expect("update");
        if g.level(tower) != last {
            changes += 1;
            last = g.level(tower);
        }
    }
    changes
}

#[test]
fn hysteresis_prevents_flicker_at_a_level_boundary() {
    let without = flicker(Hysteresis {
        margin: 0,
        updates: 1,
    });
    let with = flicker(Hysteresis {
        margin: 0,
        updates: 3,
    });
    println!("level changes over 60 oscillating ticks: {without} without hysteresis, {with} with");
    assert!(
        without >= 50,
        "the test does not cross the boundary ({without})"
    );
    assert!(with <= 1, "{with} changes with hysteresis");
    // A real move across the boundary is followed after `updates` ticks.
    let (tree, mut g) = one_child(Hysteresis {
        margin: 0,
        updates: 3,
    });
    let mut me =
        UltranautPath::to_leaf(&tree, tree.root(), DVec3::new(-150.0, 0.0, 0.0)).expect("p");
    g.full(&tree, 0.0, &me).expect("full");
    assert_eq!(g.level(CellulaId(1)), Some(0));
    me.set_offset(DVec3::new(0.0, 0.0, 0.0)).expect("offset");
    let mut seen = vec![];
    for _ in 0..4 {
        g.update(&tree, 0.0, &me).expect("update");
        seen.push(g.level(CellulaId(1)));
    }
    assert_eq!(seen, vec![Some(0), Some(0), Some(1), Some(1)]);
}

#[test]
fn incremental_update_equals_full_pass() {
    let mut rng = Rng(0xfeed);
    for round in 0..30 {
        let n = 50 + rng.below(2000) as usize;
        let (tree, content) = random_world(&mut rng, n);
        let mut budget = random_budget(&mut rng).add(&CostVector::new(5000, 50_000, 5000, 10));
        let leaf = CellulaId(rng.below(n as u64) as u32);
        let hyst = if round % 2 == 0 {
            Hysteresis {
                margin: 0,
                updates: 1,
            }
        } else {
            Hysteresis::default()
        };
        let mut inc = Generator::new(&tree, &content, budget, hyst).expect("gen");
        let mut me = UltranautPath::to_leaf(&tree, leaf, DVec3::ZERO).expect("path");
        let mut pos = DVec3::ZERO;
        let vel = rng.vec(40.0);
        let mut touched = 0;
        let moving_time = round % 3 == 0;
        let mut t = 0.0;
        for tick in 0..120 {
            pos += vel + rng.vec(2.0);
            me.set_offset(pos).expect("offset");
            if moving_time {
                t = f64::from(tick) * 0.02;
            }
            if tick % 37 == 36 {
                // A budget change mid-flight re-rations cellulae whose order was not being watched.
                budget = random_budget(&mut rng).add(&CostVector::new(2000, 20_000, 2000, 4));
                inc.set_budget(budget);
            }
            let stats = inc.update(&tree, t, &me).expect("update");
            touched += stats.evaluated;
            let mut full = Generator::new(&tree, &content, budget, hyst).expect("gen");
            full.full(&tree, t, &me).expect("full");
            let (a, b) = (inc.states(), full.states());
            for (i, (a, b)) in a.iter().zip(&b).enumerate() {
                // Pass 1 is exact at every tick.
                assert_eq!(
                    (a.instanced, a.wanted, a.need),
                    (b.instanced, b.wanted, b.need),
                    "round {round} tick {tick} cellula {i}"
                );
                if hyst.updates <= 1 {
                    assert_eq!(a, b, "round {round} tick {tick} cellula {i}");
                }
            }
        }
        // Hold still until hysteresis settles; then everything equals a full pass.
        let mut settle = 0;
        while inc.pending() > 0 && settle < 500 {
            inc.update(&tree, t, &me).expect("update");
            settle += 1;
        }
        for _ in 0..5 {
            inc.update(&tree, t, &me).expect("update");
        }
        let mut full = Generator::new(&tree, &content, budget, hyst).expect("gen");
        full.full(&tree, t, &me).expect("full");
        assert_eq!(
            inc.states(),
            full.states(),
            "round {round} after settling {settle}"
        );
        if !moving_time {
            // Dirty propagation: far fewer evaluations than 120 full passes.
            assert!(
                touched < 120 * n / 2,
                "round {round}: {touched} evaluations for {n} cellulae"
            );
        }
    }
}

/// Cellulae moved one by one (`CellulaTree::move_cellula`, as cars drive) are patched into the
/// generator's geometry and re-scored with their ancestors, not the whole world: pass 1 still
/// equals a full pass at every tick, with far fewer evaluations.
#[test]
fn moved_cellulae_are_followed_as_a_full_pass_sees_them() {
    let mut rng = Rng(0xca75);
    for round in 0..12 {
        let n = 200 + rng.below(1500) as usize;
        let (mut tree, content) = random_world(&mut rng, n);
        let budget = random_budget(&mut rng).add(&CostVector::new(5000, 50_000, 5000, 10));
        let hyst = Hysteresis {
            margin: 0,
            updates: 1,
        };
        let leaf = CellulaId(rng.below(n as u64) as u32);
        let me = UltranautPath::to_leaf(&tree, leaf, DVec3::ZERO).expect("path");
        let mut inc = Generator::new(&tree, &content, budget, hyst).expect("gen");
        inc.update(&tree, 0.0, &me).expect("update");
        // The cars: fixed cellulae off the ultranaut's path.
        let cars: Vec<CellulaId> = (1..n as u32)
            .map(CellulaId)
            .filter(|&c| {
                matches!(tree.node(c).motion(), Motion::Fixed { .. }) && !me.cellulae().contains(&c)
            })
            .take(12)
            .collect();
        let (mut evaluated, mut forced) = (0, 0);
        for tick in 0..60 {
            for &c in &cars {
                let Motion::Fixed { position } = *tree.node(c).motion() else {
                    continue;
                };
                let step = rng.vec(tree.node(c).radius().max(1.0)) * 0.3;
                tree.move_cellula(
                    c,
                    Motion::Fixed {
                        position: position + step,
                    },
                    0.0,
                )
                .expect("move");
            }
            let stats = inc.update(&tree, 0.0, &me).expect("update");
            evaluated += stats.evaluated;
            let mut full = Generator::new(&tree, &content, budget, hyst).expect("gen");
            forced += full.full(&tree, 0.0, &me).expect("full").evaluated;
            let (a, b) = (inc.states(), full.states());
            for (i, (a, b)) in a.iter().zip(&b).enumerate() {
                assert_eq!(a, b, "round {round} tick {tick} cellula {i}");
            }
        }
        assert!(
            evaluated * 2 < forced,
            "round {round}: {evaluated} evaluations in 60 ticks, {forced} in 60 full passes"
        );
    }
}

#[test]
fn a_changed_tree_is_seen_by_the_next_update() {
    let mut rng = Rng(0xbeef);
    let (mut tree, content) = random_world(&mut rng, 400);
    let budget = CostVector::new(20_000, 200_000, 20_000, 40);
    let me = UltranautPath::to_leaf(&tree, CellulaId(17), DVec3::ZERO).expect("path");
    let mut inc = Generator::new(&tree, &content, budget, Hysteresis::default()).expect("gen");
    inc.update(&tree, 0.0, &me).expect("update");
    // Move a cellula and grow radii: the generator's copy of the geometry must follow.
    for k in [3u32, 40, 41, 200] {
        tree.set_motion(
            CellulaId(k),
            Motion::Fixed {
                position: rng.vec(3000.0),
            },
        )
        .expect("motion");
    }
    tree.update_radii(0.0).expect("radii");
    let stats = inc.update(&tree, 0.0, &me).expect("update");
    assert!(stats.evaluated > 0);
    let mut full = Generator::new(&tree, &content, budget, Hysteresis::default()).expect("gen");
    full.full(&tree, 0.0, &me).expect("full");
    for (i, (a, b)) in inc.states().iter().zip(full.states()).enumerate() {
        assert_eq!(
            (a.instanced, a.wanted, a.need),
            (b.instanced, b.wanted, b.need),
            "cellula {i}"
        );
    }
}

#[test]
fn machine_probe_gives_a_budget() {
    let host = MachineProbe::host();
    assert!(host.cpu_cores >= 1);
    let b = host.budget();
    assert!(b.get(Resource::Triangles) >= 200_000 && b.get(Resource::Instructions) > 0);
    let gpu = host.with_gpu(GpuLimits {
        memory_bytes: 8 << 30,
        max_buffer_bytes: 1 << 30,
        max_texture_dimension_2d: 16384,
        software: false,
    });
    assert_eq!(gpu.budget().get(Resource::Triangles), 16_000_000);
    assert_eq!(gpu.budget().get(Resource::TextureBytes), 1 << 30);
    assert_eq!(
        parse_meminfo_total("MemTotal:       16318480 kB\nMemFree: 1 kB\n"),
        Some(16318480 * 1024)
    );
    assert_eq!(parse_meminfo_total("nothing"), None);
    assert_eq!(
        Resource::from_name("texture_bytes"),
        Some(Resource::TextureBytes)
    );
}
