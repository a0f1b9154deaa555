//! Errors of the Nucleus, each naming the tabula (serial and qualified name) involved.

use tabularium::Serial;

#[derive(Debug, thiserror::Error)]
pub enum NucleusError {
    #[error("channel {path}: {message}")]
    Channel { path: String, message: String },
    #[error(transparent)]
    Legion(#[from] tabularium::LegionError),
    #[error("tabula {name} ({serial}) does not compile:\n{errors}")]
    Compile {
        serial: Serial,
        name: String,
        errors: psaltria::CompileErrors,
    },
    #[error("tabula {name} ({serial}) has no Carmina code to run")]
    NotProcedural { serial: Serial, name: String },
    #[error("tabula {name} ({serial}) declares `{function}`, which is not an ALI host function")]
    UnknownHostFunction {
        serial: Serial,
        name: String,
        function: String,
    },
    #[error(
        "tabula {name} ({serial}): ALI function `{function}` is declared with the wrong signature; include \"ali.h\" instead of declaring it"
    )]
    HostSignature {
        serial: Serial,
        name: String,
        function: String,
    },
    #[error("tabula {name} ({serial}) stopped: {trap}")]
    Trap {
        serial: Serial,
        name: String,
        trap: psaltria::Trap,
    },
    #[error("no tabula with serial {0} in the Tabularium")]
    UnknownSerial(Serial),
    #[error("no running tabula instance {0:?} (never started, or deleted)")]
    UnknownInstance(ermes::InstanceId),
    #[error("too many tabula instances (limit {limit})")]
    TooManyInstances { limit: usize },
    #[error("generation, under tabula {name} ({serial}): {message}")]
    Generation {
        serial: Serial,
        name: String,
        message: String,
    },
    #[error("texture tabula {name} ({serial}): {message}")]
    Texture {
        serial: Serial,
        name: String,
        message: String,
    },
    #[error("tabula instance {0:?} is not the avatar of a visitor (input for avatars only)")]
    NotAnAvatar(ermes::InstanceId),
    #[error("distributed Nucleus: {0}")]
    Part(String),
    #[error("input: {0}")]
    UnsupportedInput(&'static str),
    #[error("Ermes: {0}")]
    Bus(#[from] ermes::BusError),
}
