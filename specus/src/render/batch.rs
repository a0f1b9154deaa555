//! The draw plan of a frame (seed G3): opaque objects first, sorted by state (pipeline, material,
//! primitives) so that identical (primitives, material) pairs become one instanced draw; then the
//! blended objects, sorted far to near by camera-relative distance, consecutive identical pairs
//! merged into one instanced draw (instances draw in order, so the far-to-near order is kept).
//!
//! Pure functions over plain keys: unit-tested without a GPU.

use std::cmp::Ordering;

use ermes::NodeId;

use super::resources::MaterialKey;
use crate::scene::ContentKey;

/// What the plan needs to know of one visible object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrawKey {
    pub mesh: NodeId,
    /// The primitives' content: equal content shares one GPU mesh.
    pub primitives: ContentKey,
    pub material: MaterialKey,
    /// Drawn in the blend pass (alpha blending, no depth writes).
    pub transparent: bool,
    /// Camera-relative distance to the object's bounding-sphere centre.
    pub distance: f64,
}

/// One instanced draw call: instances `first..first + count` of the plan's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Batch {
    pub primitives: ContentKey,
    pub material: MaterialKey,
    pub transparent: bool,
    pub first: u32,
    pub count: u32,
}

/// The frame's draw plan: `order[i]` is the key index of instance `i`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DrawPlan {
    pub order: Vec<usize>,
    pub batches: Vec<Batch>,
    /// Where the batches' indirect arguments start in the frame's argument buffer, in bytes
    /// (`super::indirect`); `None`: drawn batch by batch.
    pub indirect: Option<u64>,
}

/// Indices of `items` (mesh node, distance) sorted far to near; equal distances keep a deterministic
/// order by ascending node id. Distances compare with `total_cmp`, so the order is total.
pub fn far_to_near(items: &[(NodeId, f64)]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..items.len()).collect();
    idx.sort_by(|&a, &b| {
        let (na, da) = items[a];
        let (nb, db) = items[b];
        db.total_cmp(&da).then(na.cmp(&nb))
    });
    idx
}

fn state_order(a: &DrawKey, b: &DrawKey) -> Ordering {
    a.material
        .cmp(&b.material)
        .then(a.primitives.cmp(&b.primitives))
        .then(a.mesh.cmp(&b.mesh))
}

/// The indices of the opaque keys in state order (material, primitives, mesh). The order does not
/// depend on the camera, so the renderer computes it once per extraction.
pub fn opaque_state_order(keys: &[DrawKey]) -> Vec<usize> {
    let mut opaque: Vec<usize> = (0..keys.len()).filter(|&i| !keys[i].transparent).collect();
    opaque.sort_by(|&a, &b| state_order(&keys[a], &keys[b]));
    opaque
}

/// The indices of the transparent keys among `candidates`, far to near by `distance`.
pub fn transparent_order(
    keys: &[DrawKey],
    candidates: impl IntoIterator<Item = usize>,
) -> Vec<usize> {
    let blended: Vec<usize> = candidates
        .into_iter()
        .filter(|&i| keys[i].transparent)
        .collect();
    let pairs: Vec<(NodeId, f64)> = blended
        .iter()
        .map(|&i| (keys[i].mesh, keys[i].distance))
        .collect();
    far_to_near(&pairs)
        .into_iter()
        .map(|j| blended[j])
        .collect()
}

/// Plans the frame: opaque instances sorted by state, then transparent ones far to near, each run of
/// the same (primitives, material) in a pass one [`Batch`].
pub fn plan_draws(keys: &[DrawKey]) -> DrawPlan {
    let opaque = opaque_state_order(keys);
    let blended = transparent_order(keys, 0..keys.len());
    plan_in_order(keys, opaque.into_iter().chain(blended).collect())
}

/// Batches an instance order that is already opaque-in-state-order then transparent-far-to-near:
/// consecutive keys of the same pass and (primitives, material) share one [`Batch`].
pub fn plan_in_order(keys: &[DrawKey], order: Vec<usize>) -> DrawPlan {
    let mut batches: Vec<Batch> = Vec::new();
    for (n, &i) in order.iter().enumerate() {
        let k = &keys[i];
        match batches.last_mut() {
            Some(b)
                if b.primitives == k.primitives
                    && b.material == k.material
                    && b.transparent == k.transparent =>
            {
                b.count += 1;
            }
            _ => batches.push(Batch {
                primitives: k.primitives,
                material: k.material,
                transparent: k.transparent,
                first: n as u32,
                count: 1,
            }),
        }
    }
    DrawPlan {
        order,
        batches,
        indirect: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(mesh: u32, prims: u32, mat: u32, transparent: bool, distance: f64) -> DrawKey {
        DrawKey {
            mesh: NodeId(mesh),
            primitives: [u64::from(prims), 7],
            material: MaterialKey {
                material: Some([u64::from(mat), 9]),
                textures: None,
            },
            transparent,
            distance,
        }
    }

    #[test]
    fn far_to_near_sorts_by_distance_descending_ties_by_node_id() {
        let items = [
            (NodeId(5), 1.0),
            (NodeId(3), 10.0),
            (NodeId(9), 5.0),
            (NodeId(2), 5.0),
            (NodeId(7), 1e12),
        ];
        assert_eq!(far_to_near(&items), vec![4, 1, 3, 2, 0]);
        // Input order does not matter for ties.
        let swapped = [items[0], items[1], items[3], items[2], items[4]];
        assert_eq!(far_to_near(&swapped), vec![4, 1, 2, 3, 0]);
        assert_eq!(swapped[2].0, NodeId(2));
        assert!(far_to_near(&[]).is_empty());
    }

    #[test]
    fn opaque_first_then_transparent_far_to_near() {
        let keys = [
            key(1, 100, 200, true, 2.0),
            key(2, 100, 200, false, 9.0),
            key(3, 101, 201, true, 8.0),
            key(4, 100, 200, false, 1.0),
            key(5, 100, 200, true, 5.0),
        ];
        let plan = plan_draws(&keys);
        assert_eq!(plan.order, vec![1, 3, 2, 4, 0]);
        let shape: Vec<(bool, u32, u32)> = plan
            .batches
            .iter()
            .map(|b| (b.transparent, b.first, b.count))
            .collect();
        // Opaque 2 and 4 share (primitives, material): one instanced draw. The transparent ones are
        // 3 (8 m), 5 (5 m), 1 (2 m); 5 and 1 are the same pair and adjacent, so they merge.
        assert_eq!(shape, vec![(false, 0, 2), (true, 2, 1), (true, 3, 2)]);
    }

    #[test]
    fn repeated_pairs_are_instanced_and_state_sorted() {
        // 1000 objects of 10 meshes x 2 materials, interleaved: 20 draws.
        let keys: Vec<DrawKey> = (0..1000)
            .map(|i| key(1000 + i, i % 10, 50 + (i / 10) % 2, false, f64::from(i)))
            .collect();
        let plan = plan_draws(&keys);
        assert_eq!(plan.batches.len(), 20);
        assert_eq!(plan.batches.iter().map(|b| b.count).sum::<u32>(), 1000);
        // Sorted by material first, then primitives: each material's bind group is set once.
        let mats: Vec<_> = plan.batches.iter().map(|b| b.material).collect();
        assert!(mats.windows(2).all(|w| w[0] <= w[1]));
        for b in &plan.batches {
            for &i in &plan.order[b.first as usize..(b.first + b.count) as usize] {
                assert_eq!(
                    (keys[i].primitives, keys[i].material),
                    (b.primitives, b.material)
                );
            }
        }
    }

    #[test]
    fn transparent_runs_split_when_another_pair_is_between() {
        let keys = [
            key(1, 100, 200, true, 3.0),
            key(2, 101, 200, true, 2.0),
            key(3, 100, 200, true, 1.0),
        ];
        let plan = plan_draws(&keys);
        assert_eq!(plan.order, vec![0, 1, 2]);
        assert_eq!(plan.batches.len(), 3, "order beats instancing for blending");
    }
}
