//! A lighter's environment map as SH light (seed H2, H3): the texture node attached to the lighter,
//! read as an equirectangular image of the world's surroundings ([`ermes::LighterDesc`]), is
//! projected once per image and order in the world's frame ([`project_equirect_channels`]) and
//! kept; each frame its coefficients are turned into the lighter group's frame by an SH rotation
//! ([`Rotation`]) and scaled, so turning the group, or changing the scale, projects nothing again.

use std::collections::HashMap;
use std::sync::Arc;

use ermes::{NodeId, SgNodeDesc};
use glam::{DMat3, DMat4};

use super::srgb_to_linear;
use crate::scene::{ContentKey, SceneGraph};
use crate::sh::{Rotation, project_equirect_channels};

/// The world-frame coefficients of one map, per colour channel.
pub(crate) type EnvironmentCoefficients = Arc<[Vec<f64>; 3]>;

/// Projected maps by (image content, order); what no lighter asked for since the last
/// [`EnvironmentCache::sweep`] is dropped then.
#[derive(Debug, Default)]
pub(crate) struct EnvironmentCache {
    maps: HashMap<(ContentKey, usize), (EnvironmentCoefficients, bool)>,
}

impl EnvironmentCache {
    /// The world-frame coefficients of texture node `node` (whose content is `key`) at `order`,
    /// projected on first use. `None` when the node holds no image.
    pub(crate) fn world(
        &mut self,
        scene: &SceneGraph,
        node: NodeId,
        key: ContentKey,
        order: usize,
    ) -> Option<EnvironmentCoefficients> {
        if let Some((c, used)) = self.maps.get_mut(&(key, order)) {
            *used = true;
            return Some(c.clone());
        }
        let Some(SgNodeDesc::Texture(t)) = scene.node(node).and_then(|n| n.desc()) else {
            return None;
        };
        // Linear radiance: the texel's value is the light an open face would get from a whole sky
        // of it (radiance `value / π`).
        let inv_pi = std::f32::consts::FRAC_1_PI;
        let texels: Vec<[f32; 3]> = t
            .rgba8
            .chunks_exact(4)
            .map(|p| [p[0], p[1], p[2]].map(|c| srgb_to_linear(c) * inv_pi))
            .collect();
        // A texture node's size and bytes agree (validated on arrival) and sRGB bytes give finite,
        // non-negative radiances, so the projection cannot fail; a node that still disagrees
        // lights nothing.
        let c: EnvironmentCoefficients =
            Arc::new(project_equirect_channels(order, t.width, t.height, &texels).ok()?);
        self.maps.insert((key, order), (c.clone(), true));
        Some(c)
    }

    /// Forgets the maps not asked for since the last sweep.
    pub(crate) fn sweep(&mut self) {
        self.maps.retain(|_, (_, used)| std::mem::take(used));
    }

    /// Maps held.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.maps.len()
    }
}

/// The rotation that takes the root's directions into a group's frame, from `to_root` (the group's
/// directions into the root's, [`crate::scene::ExtractedLighter::to_root`]), any scale taken out.
pub(crate) fn world_to_group_rotation(to_root: DMat3) -> DMat3 {
    let (_, q, _) = DMat4::from_mat3(to_root).to_scale_rotation_translation();
    DMat3::from_quat(q.normalize().inverse())
}

/// `world` coefficients seen from a group whose frame is `world_to_group` (a rotation) away from the
/// world's, times `scale`: `f(R ω)` for `R = world_to_group⁻¹` is `M(world_to_group) c`.
pub(crate) fn in_group_frame(
    world: &[Vec<f64>; 3],
    world_to_group: DMat3,
    order: usize,
    scale: f64,
) -> [Vec<f64>; 3] {
    let rotation = Rotation::new(world_to_group, order);
    world.clone().map(|mut c| {
        rotation.apply(&mut c);
        c.iter_mut().for_each(|v| *v *= scale);
        c
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sh::{eval, sky};
    use ermes::{SgMessage, SgNodeKind, TextureDesc};
    use glam::{DQuat, DVec3};

    #[test]
    fn a_turned_group_sees_the_world_sky_turned_back() {
        // A sky bright towards the world's +x, seen from a group turned 90° about z (the group's
        // +x along the world's +y) and scaled: the bright side is along the group's -y.
        let order = 6;
        let up = sky(order, DVec3::X, 1.0, 0.3, 0.05);
        let world = [up.clone(), up.clone(), up];
        let turn = DMat3::from_quat(DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2))
            * DMat3::from_diagonal(DVec3::splat(2.5));
        let r = world_to_group_rotation(turn);
        let got = in_group_frame(&world, r, order, 2.0);
        let want = sky(order, -DVec3::Y, 1.0, 0.3, 0.05);
        for channel in &got {
            for (g, w) in channel.iter().zip(&want) {
                assert!((g - 2.0 * w).abs() < 1e-12, "{g} vs {}", 2.0 * w);
            }
        }
        // And the radiance the group reads along its -y is the world's along +x.
        let d = eval(order, -DVec3::Y);
        let e = eval(order, DVec3::X);
        let a: f64 = got[0].iter().zip(&d).map(|(c, y)| c * y).sum();
        let b: f64 = world[0].iter().zip(&e).map(|(c, y)| c * y).sum();
        assert!((a - 2.0 * b).abs() < 1e-12, "{a} {b}");
    }

    #[test]
    fn a_map_is_projected_once_and_forgotten_when_no_lighter_asks_for_it() {
        let mut scene = SceneGraph::new();
        let tex = NodeId(7);
        // A uniform white map: the uniform sky of 1.
        let desc = SgNodeDesc::Texture(TextureDesc {
            width: 8,
            height: 4,
            rgba8: vec![255; 8 * 4 * 4],
            ..TextureDesc::default()
        });
        for m in [
            SgMessage::CreateSgNode {
                id: tex,
                kind: SgNodeKind::Texture,
            },
            SgMessage::SetSgNode {
                id: tex,
                desc: Box::new(desc),
            },
        ] {
            scene.apply(&m).expect("valid");
        }
        let key = scene.node(tex).and_then(|n| n.content()).expect("content");
        let mut cache = EnvironmentCache::default();
        let c = cache.world(&scene, tex, key, 3).expect("an image");
        let want = sky(3, DVec3::Z, 1.0, 1.0, 1.0);
        assert!(
            (c[1][0] - want[0]).abs() < 1e-6 * want[0],
            "{} {}",
            c[1][0],
            want[0]
        );
        assert!(Arc::ptr_eq(
            &c,
            &cache.world(&scene, tex, key, 3).expect("kept")
        ));
        cache.world(&scene, tex, key, 2).expect("another order");
        assert_eq!(cache.len(), 2);
        cache.sweep();
        assert_eq!(cache.len(), 2, "both were asked for");
        cache.world(&scene, tex, key, 3);
        cache.sweep();
        assert_eq!(cache.len(), 1, "order 2 was not asked for");
        assert!(
            cache.world(&scene, NodeId(8), key, 4).is_none(),
            "no such node"
        );
    }
}
