//! Live overrides of what a scene asks for, for a viewer's toggles (the desktop viewer's shadow
//! technique and fog switches): applied to each extraction before anything is derived from it, so
//! the frame is exactly the scene's frame had its shadowers and fog nodes said so. They are render
//! settings, not scene content: a recording does not hold them.

use ermes::{ShadowBias, ShadowFilter, ShadowWarp};

use crate::scene::Extracted;

/// What a viewer overrides.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ViewOverrides {
    pub shadows: ShadowOverride,
    /// Ignore every fog node.
    pub no_fog: bool,
    /// Debug overlays drawn over the frame.
    pub debug: DebugViews,
}

/// The debug views of a frame ([`super::passes::overlays`]): they draw over the frame the scene
/// makes and change nothing else of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DebugViews {
    /// Every drawn triangle's edges (where the device rasterises polygons as lines:
    /// [`super::Renderer::has_wireframe`]).
    pub wireframe: bool,
    /// The bounding sphere of every drawable that culling kept.
    pub bounds: bool,
    pub inset: DebugInset,
}

/// What the bottom-right inset shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DebugInset {
    #[default]
    None,
    /// The depth map of the first shadower that has one this frame: white near the light, dark
    /// grey at the far plane, dark blue where nothing was drawn.
    ShadowMap,
    /// The blurred gradient shadow mask of the first shadower (only gradient shadowers have one;
    /// otherwise nothing is drawn).
    ShadowMask,
}

/// The shadows a viewer asks for.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ShadowOverride {
    /// As the scene's shadowers say.
    #[default]
    Scene,
    /// No shadows at all.
    Off,
    /// Every shadower with this technique (its light, scope and cascades stay the scene's).
    Technique(ShadowTechnique),
}

/// A shadower's technique and parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShadowTechnique {
    pub map_size: u32,
    pub filter: ShadowFilter,
    pub bias: ShadowBias,
    pub warp: ShadowWarp,
}

impl ViewOverrides {
    /// Whether going from `self` to `other` changes what is extracted (not only what is drawn
    /// over it).
    pub(crate) fn changes_extraction(&self, other: &ViewOverrides) -> bool {
        self.shadows != other.shadows || self.no_fog != other.no_fog
    }

    /// Rewrites an extraction as the overrides say.
    pub(crate) fn apply(&self, ex: &mut Extracted) {
        if self.no_fog {
            ex.drawables.iter_mut().for_each(|d| d.fog = None);
        }
        match self.shadows {
            ShadowOverride::Scene => {}
            ShadowOverride::Off => {
                ex.shadowers.clear();
                ex.drawables.iter_mut().for_each(|d| d.shadowers = 0);
            }
            ShadowOverride::Technique(t) => {
                for s in &mut ex.shadowers {
                    s.desc.map_size = t.map_size;
                    s.desc.filter = t.filter;
                    s.desc.bias = t.bias;
                    s.desc.warp = if s.desc.cascades > 1 {
                        ShadowWarp::Uniform
                    } else {
                        t.warp
                    };
                }
            }
        }
    }
}
