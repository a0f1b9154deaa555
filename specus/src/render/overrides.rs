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
