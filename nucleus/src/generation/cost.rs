//! Cost and resource vectors (seed 4.1.7, first pass, step 3): how much of each key resource a detail
//! level needs, or a budget allows.
//!
//! A [`CostVector`] is a fixed array indexed by [`Resource`]; adding a resource means adding a variant
//! (and its name) — every sum, comparison and allocation works per component. Amounts are integers
//! (triangles, bytes, instructions, channels), so sums are exact and "never over budget" is an exact
//! statement; arithmetic saturates instead of wrapping.

use std::fmt;

/// The key resources a cellula's content costs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Resource {
    /// Triangles drawn per frame.
    Triangles = 0,
    /// Texture memory on the GPU, in bytes.
    TextureBytes = 1,
    /// Carmina instructions executed per tick.
    Instructions = 2,
    /// Audio channels playing.
    AudioChannels = 3,
}

impl Resource {
    pub const COUNT: usize = 4;
    pub const ALL: [Resource; Resource::COUNT] = [
        Resource::Triangles,
        Resource::TextureBytes,
        Resource::Instructions,
        Resource::AudioChannels,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Resource::Triangles => "triangles",
            Resource::TextureBytes => "texture_bytes",
            Resource::Instructions => "instructions",
            Resource::AudioChannels => "audio_channels",
        }
    }

    pub fn from_name(name: &str) -> Option<Resource> {
        Resource::ALL.into_iter().find(|r| r.name() == name)
    }
}

/// An amount of every [`Resource`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct CostVector(pub [u64; Resource::COUNT]);

impl CostVector {
    pub const ZERO: CostVector = CostVector([0; Resource::COUNT]);
    pub const MAX: CostVector = CostVector([u64::MAX; Resource::COUNT]);

    pub fn new(triangles: u64, texture_bytes: u64, instructions: u64, audio_channels: u64) -> Self {
        CostVector([triangles, texture_bytes, instructions, audio_channels])
    }

    pub fn get(&self, r: Resource) -> u64 {
        self.0[r as usize]
    }

    pub fn set(&mut self, r: Resource, v: u64) {
        self.0[r as usize] = v;
    }

    pub fn is_zero(&self) -> bool {
        self.0.iter().all(|&v| v == 0)
    }

    /// Component-wise saturating sum.
    pub fn add(&self, o: &CostVector) -> CostVector {
        let mut r = *self;
        r.add_assign(o);
        r
    }

    pub fn add_assign(&mut self, o: &CostVector) {
        for (a, b) in self.0.iter_mut().zip(o.0) {
            *a = a.saturating_add(b);
        }
    }

    /// Component-wise saturating difference (0 where `o` is larger).
    pub fn sub(&self, o: &CostVector) -> CostVector {
        let mut r = *self;
        for (a, b) in r.0.iter_mut().zip(o.0) {
            *a = a.saturating_sub(b);
        }
        r
    }

    /// Component-wise minimum.
    pub fn min(&self, o: &CostVector) -> CostVector {
        let mut r = *self;
        for (a, b) in r.0.iter_mut().zip(o.0) {
            *a = (*a).min(b);
        }
        r
    }

    /// Whether every component is at most `budget`'s.
    pub fn fits(&self, budget: &CostVector) -> bool {
        self.0.iter().zip(budget.0).all(|(&a, b)| a <= b)
    }
}

impl fmt::Display for CostVector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, r) in Resource::ALL.iter().enumerate() {
            if i > 0 {
                f.write_str(" ")?;
            }
            write!(f, "{}={}", r.name(), self.0[i])?;
        }
        Ok(())
    }
}

/// One level of detail of a cellula's own content.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetailLevel {
    /// The smallest weighted angular size (importance × radius / distance) at which this level is worth
    /// generating. Level 0's is the threshold for instancing the cellula at all.
    pub min_score: f64,
    /// What the level costs (the cellula's own content only, not its children).
    pub cost: CostVector,
}

/// What the author says about a cellula's content, for generation.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Content {
    /// Author-defined importance coefficient (seed 4.1.7, step 7); 0 never instances the cellula.
    pub importance: f64,
    /// The smallest weighted angular size at which the cellula is instanced (its children considered).
    /// A cellula with no levels of its own (a grouping frame) is instanced by this alone.
    pub min_score: f64,
    /// Detail levels, cheapest first: `min_score` and every cost component non-decreasing.
    pub levels: Vec<DetailLevel>,
}

impl Content {
    /// Checks the rules above; returns what is wrong.
    pub fn validate(&self) -> Result<(), &'static str> {
        if !(self.importance.is_finite() && self.importance >= 0.0) {
            return Err("importance must be finite and >= 0");
        }
        if !(self.min_score.is_finite() && self.min_score >= 0.0) {
            return Err("min_score must be finite and >= 0");
        }
        if self.levels.len() >= usize::from(u8::MAX) {
            return Err("at most 254 detail levels");
        }
        for l in &self.levels {
            if !(l.min_score.is_finite() && l.min_score >= 0.0) {
                return Err("level min_score must be finite and >= 0");
            }
        }
        for w in self.levels.windows(2) {
            if w[1].min_score < w[0].min_score {
                return Err("level min_score must not decrease");
            }
            if !w[0].cost.fits(&w[1].cost) {
                return Err("level costs must not decrease");
            }
        }
        Ok(())
    }
}
