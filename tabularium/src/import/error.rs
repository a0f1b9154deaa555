//! Why an import failed. Every error names the model file and, where there is one, the JSON path of
//! the element at fault (`meshes[0].primitives[1].attributes.POSITION`, `accessors[3]`, `buffers[0]`),
//! so a bad model can be fixed without guessing. An import that fails writes nothing.

use std::path::PathBuf;

/// An import failure.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("{file}: cannot read: {source}")]
    Read {
        file: PathBuf,
        source: std::io::Error,
    },
    #[error("{file}: not a glTF 2.0 file: {problem}")]
    Container { file: PathBuf, problem: String },
    #[error("{file}: invalid glTF JSON: {source}")]
    Json {
        file: PathBuf,
        source: gltf::json::Error,
    },
    #[error("{file}: {path}: {problem}")]
    Invalid {
        file: PathBuf,
        path: String,
        problem: String,
    },
    #[error("{file}: {path}: cannot read {resource}: {source}")]
    MissingResource {
        file: PathBuf,
        path: String,
        resource: PathBuf,
        source: std::io::Error,
    },
    #[error("{file}: {path}: {problem}")]
    Accessor {
        file: PathBuf,
        path: String,
        problem: String,
    },
    #[error("{file}: {path}: image: {problem}")]
    Image {
        file: PathBuf,
        path: String,
        problem: String,
    },
    #[error(
        "{file}: {path}: the model requires extension {name}, which this importer does not support (it supports {})",
        crate::import::source::SUPPORTED_EXTENSIONS.join(", ")
    )]
    UnsupportedExtension {
        file: PathBuf,
        path: String,
        name: String,
    },
    #[error("{file}: {path}: the node hierarchy has a cycle through nodes[{node}]")]
    Cycle {
        file: PathBuf,
        path: String,
        node: usize,
    },
    #[error("{file}: {what} exceeds the import limit of {limit}")]
    Limit {
        file: PathBuf,
        what: String,
        limit: u64,
    },
    #[error("`{0}` is not a C identifier, so it cannot name a legion")]
    BadLegionName(String),
    #[error(
        "serial collision: {new} and {existing} both have serial {serial}; import into another legion (--legion)"
    )]
    SerialCollision {
        new: String,
        existing: String,
        serial: crate::Serial,
    },
    #[error(transparent)]
    Store(#[from] crate::StoreError),
}

/// The model file and helpers that build errors naming it.
#[derive(Debug, Clone)]
pub(crate) struct Ctx {
    pub file: PathBuf,
}

impl Ctx {
    pub fn invalid(&self, path: impl Into<String>, problem: impl Into<String>) -> ImportError {
        ImportError::Invalid {
            file: self.file.clone(),
            path: path.into(),
            problem: problem.into(),
        }
    }

    pub fn accessor(&self, path: impl Into<String>, problem: impl Into<String>) -> ImportError {
        ImportError::Accessor {
            file: self.file.clone(),
            path: path.into(),
            problem: problem.into(),
        }
    }

    pub fn image(&self, path: impl Into<String>, problem: impl Into<String>) -> ImportError {
        ImportError::Image {
            file: self.file.clone(),
            path: path.into(),
            problem: problem.into(),
        }
    }

    pub fn container(&self, problem: impl Into<String>) -> ImportError {
        ImportError::Container {
            file: self.file.clone(),
            problem: problem.into(),
        }
    }

    pub fn limit(&self, what: impl Into<String>, limit: u64) -> ImportError {
        ImportError::Limit {
            file: self.file.clone(),
            what: what.into(),
            limit,
        }
    }
}
