//! The stored tabula record and its binary format (issue 5).
//!
//! A [`Record`] is one version of one tabula: its serial, its version, its three portions — Interface
//! ([`Param`]s), Procedural ([`Procedural`]: Carmina C source plus a tag of what it was compiled with),
//! Data ([`DataEntry`]: typed byte blobs) — and its [`Reference`]s to other tabulae by serial. A
//! referenced tabula (a "wheel" used by truck, car and tractor) is stored once; a reference without a
//! pinned version always means the latest version of its target, so a new version of the wheel is picked
//! up by every world that references it, unless the reference pins a version.
//!
//! # The format, version 1
//!
//! All integers are little-endian. `varint` is unsigned LEB128 (7 bits a byte, low group first, the top
//! bit set on every byte but the last), at most 10 bytes for a `u64`: a serial's byte length grows with
//! its value and no fixed width is reserved. `str` is a `varint` byte length followed by that many bytes
//! of UTF-8; `bytes` is a `varint` length followed by raw bytes; `flag` is one byte, 0 or 1.
//!
//! ```text
//! offset size  field
//! 0      4     magic        "UTAB" (0x55 0x54 0x41 0x42)
//! 4      2     format       u16, = 1 (FORMAT_VERSION); any other value is rejected
//! 6      4     body_len     u32, byte length of the body; the record is exactly 14 + body_len bytes
//! 10     4     crc32        u32, CRC-32 (IEEE 802.3, as `crc32fast`) of the body bytes
//! 14     ...   body:
//!   serial       varint
//!   version      varint     (1 is the first version; 0 is never stored)
//!   legion       str        (empty for a tabula outside any legion)
//!   name         str
//!   interface    varint n, then n times:
//!     name         str
//!     type         u8       0 bool, 1 int, 2 float, 3 text, 4 vec3, 5 tabula
//!     default      by type: bool = flag; int = i64 (8 bytes); float = f64 (8 bytes);
//!                  text = str; vec3 = 3 × f64; tabula = varint serial
//!     range        flag, then if 1: min f64, max f64
//!     description  str
//!   procedural   flag, then if 1:
//!     source_path  str      (where the source was read from, for diagnostics)
//!     source       str      (the Carmina C source)
//!     compiled     flag, then if 1:
//!       compiler     str    (compiler version tag, e.g. "psaltria 0.1.0")
//!       hash         32 bytes, SHA-256 of what was compiled (see [`Compiled`])
//!   data         varint n, then n times:
//!     name         str
//!     kind         u8       0 mesh, 1 material, 2 texture, 3 sound, 4 animation, 5 text, 6 other
//!     bytes        bytes
//!   references   varint n, then n times:
//!     serial       varint
//!     pinned       flag, then if 1: version varint
//! ```
//!
//! Decoding checks, in order: the header is complete, the magic, the format version, that `body_len`
//! matches the bytes present, the CRC, then parses the body; bytes left after the last field are an
//! error. It never panics and never allocates more than the input's size: every failure is a
//! [`DecodeError`] naming the byte offset (from the start of the record) and the field.
//!
//! **The compiled form.** Psaltria's `Program` has no serialisation yet, so a record does not hold the
//! compiled program itself: it holds the source and, once compiled, a [`Compiled`] tag — the compiler
//! version and a SHA-256 of the translation unit as compiled (source plus included headers). A runtime
//! recompiles from the source and may trust a cached program only when both match. When Psaltria gains a
//! stable program encoding, it becomes a new field under a new format version.

use crate::serial::Serial;

/// The magic at the start of every record.
pub const MAGIC: [u8; 4] = *b"UTAB";
/// The format version this code writes and reads.
pub const FORMAT_VERSION: u16 = 1;
/// Header bytes before the body: magic, format, body length, CRC.
pub const HEADER_LEN: usize = 14;

/// A typed parameter value of the Interface portion.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Bool(bool),
    Int(i64),
    Float(f64),
    Text(String),
    Vec3([f64; 3]),
    /// A tabula chosen by serial (e.g. which wheel a car uses).
    Tabula(Serial),
}

impl ParamValue {
    fn tag(&self) -> u8 {
        match self {
            ParamValue::Bool(_) => 0,
            ParamValue::Int(_) => 1,
            ParamValue::Float(_) => 2,
            ParamValue::Text(_) => 3,
            ParamValue::Vec3(_) => 4,
            ParamValue::Tabula(_) => 5,
        }
    }

    /// The type's name, as `tabularium show` prints it.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Bool(_) => "bool",
            ParamValue::Int(_) => "int",
            ParamValue::Float(_) => "float",
            ParamValue::Text(_) => "text",
            ParamValue::Vec3(_) => "vec3",
            ParamValue::Tabula(_) => "tabula",
        }
    }
}

/// One parameter of the Interface portion; its type is the type of `default`.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    pub name: String,
    pub default: ParamValue,
    /// Inclusive bounds for numeric parameters.
    pub range: Option<(f64, f64)>,
    pub description: String,
}

/// What a Procedural portion was compiled with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Compiled {
    /// The compiler version tag, e.g. `psaltria 0.1.0`.
    pub compiler: String,
    /// SHA-256 of the translation unit as compiled (the source and the headers it included).
    pub hash: [u8; 32],
}

impl Compiled {
    /// The tag for a translation unit made of `parts` (the source, then each included header's text, in
    /// the order the preprocessor read them), compiled by `compiler`. Each part is length-prefixed in
    /// the hash, so moving bytes between parts changes it.
    pub fn of_parts<'a>(compiler: &str, parts: impl IntoIterator<Item = &'a [u8]>) -> Compiled {
        use sha2::Digest;
        let mut h = sha2::Sha256::new();
        for p in parts {
            h.update((p.len() as u64).to_le_bytes());
            h.update(p);
        }
        Compiled {
            compiler: compiler.to_string(),
            hash: h.finalize().into(),
        }
    }

    /// The hash as lowercase hex.
    pub fn hash_hex(&self) -> String {
        self.hash.iter().map(|b| format!("{b:02x}")).collect()
    }
}

/// The Procedural portion: Carmina C source and what it was compiled with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Procedural {
    pub source_path: String,
    pub source: String,
    pub compiled: Option<Compiled>,
}

/// The kind of a Data item.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DataKind {
    Mesh,
    Material,
    Texture,
    Sound,
    Animation,
    Text,
    Other,
}

impl DataKind {
    const ALL: [DataKind; 7] = [
        DataKind::Mesh,
        DataKind::Material,
        DataKind::Texture,
        DataKind::Sound,
        DataKind::Animation,
        DataKind::Text,
        DataKind::Other,
    ];

    fn tag(self) -> u8 {
        self as u8
    }

    fn from_tag(tag: u8) -> Option<DataKind> {
        DataKind::ALL.get(usize::from(tag)).copied()
    }

    /// The kind of a file by its extension (case-insensitive); unknown extensions are `Other`.
    pub fn from_file_name(name: &str) -> DataKind {
        let ext = name
            .rsplit_once('.')
            .map(|(_, e)| e.to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "gltf" | "glb" | "obj" | "ply" | "stl" => DataKind::Mesh,
            "mtl" | "mat" => DataKind::Material,
            "png" | "jpg" | "jpeg" | "ktx2" | "dds" | "bmp" | "tga" => DataKind::Texture,
            "wav" | "ogg" | "flac" | "mp3" => DataKind::Sound,
            "anim" | "bvh" => DataKind::Animation,
            "txt" | "md" | "json" | "toml" => DataKind::Text,
            _ => DataKind::Other,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            DataKind::Mesh => "mesh",
            DataKind::Material => "material",
            DataKind::Texture => "texture",
            DataKind::Sound => "sound",
            DataKind::Animation => "animation",
            DataKind::Text => "text",
            DataKind::Other => "other",
        }
    }
}

/// One named item of the Data portion.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DataEntry {
    pub name: String,
    pub kind: DataKind,
    pub bytes: Vec<u8>,
}

/// A reference to another tabula by serial. Without a pin it means the target's latest version.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Reference {
    pub serial: Serial,
    pub pinned: Option<u64>,
}

/// One version of one tabula, as stored.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub serial: Serial,
    /// 1 for the first version; the store assigns versions on `put`.
    pub version: u64,
    pub legion: String,
    pub name: String,
    pub interface: Vec<Param>,
    pub procedural: Option<Procedural>,
    pub data: Vec<DataEntry>,
    pub references: Vec<Reference>,
}

impl Record {
    /// An empty record (no portions, no references) at version 1.
    pub fn new(serial: Serial, legion: &str, name: &str) -> Record {
        Record {
            serial,
            version: 1,
            legion: legion.to_string(),
            name: name.to_string(),
            interface: Vec::new(),
            procedural: None,
            data: Vec::new(),
            references: Vec::new(),
        }
    }

    /// `legion/name`.
    pub fn qualified_name(&self) -> String {
        format!("{}/{}", self.legion, self.name)
    }

    /// Whether two records hold the same tabula content, whatever their versions.
    pub fn same_content(&self, other: &Record) -> bool {
        Record {
            version: other.version,
            ..self.clone()
        } == *other
    }

    /// The encoded record: header and body (see the module doc).
    pub fn encode(&self) -> Vec<u8> {
        let mut body =
            Vec::with_capacity(64 + self.data.iter().map(|d| d.bytes.len()).sum::<usize>());
        put_varint(&mut body, self.serial.0);
        put_varint(&mut body, self.version);
        put_str(&mut body, &self.legion);
        put_str(&mut body, &self.name);
        put_varint(&mut body, self.interface.len() as u64);
        for p in &self.interface {
            put_str(&mut body, &p.name);
            body.push(p.default.tag());
            match &p.default {
                ParamValue::Bool(b) => body.push(u8::from(*b)),
                ParamValue::Int(i) => body.extend_from_slice(&i.to_le_bytes()),
                ParamValue::Float(f) => body.extend_from_slice(&f.to_le_bytes()),
                ParamValue::Text(t) => put_str(&mut body, t),
                ParamValue::Vec3(v) => {
                    for c in v {
                        body.extend_from_slice(&c.to_le_bytes());
                    }
                }
                ParamValue::Tabula(s) => put_varint(&mut body, s.0),
            }
            match p.range {
                None => body.push(0),
                Some((lo, hi)) => {
                    body.push(1);
                    body.extend_from_slice(&lo.to_le_bytes());
                    body.extend_from_slice(&hi.to_le_bytes());
                }
            }
            put_str(&mut body, &p.description);
        }
        match &self.procedural {
            None => body.push(0),
            Some(proc_) => {
                body.push(1);
                put_str(&mut body, &proc_.source_path);
                put_str(&mut body, &proc_.source);
                match &proc_.compiled {
                    None => body.push(0),
                    Some(c) => {
                        body.push(1);
                        put_str(&mut body, &c.compiler);
                        body.extend_from_slice(&c.hash);
                    }
                }
            }
        }
        put_varint(&mut body, self.data.len() as u64);
        for d in &self.data {
            put_str(&mut body, &d.name);
            body.push(d.kind.tag());
            put_varint(&mut body, d.bytes.len() as u64);
            body.extend_from_slice(&d.bytes);
        }
        put_varint(&mut body, self.references.len() as u64);
        for r in &self.references {
            put_varint(&mut body, r.serial.0);
            match r.pinned {
                None => body.push(0),
                Some(v) => {
                    body.push(1);
                    put_varint(&mut body, v);
                }
            }
        }
        let mut out = Vec::with_capacity(HEADER_LEN + body.len());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        // A body over 4 GiB cannot be represented; such a record is refused by the store before encoding.
        out.extend_from_slice(&u32::try_from(body.len()).unwrap_or(u32::MAX).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&body).to_le_bytes());
        out.extend_from_slice(&body);
        out
    }

    /// Decodes a record; see the module doc for what is checked.
    pub fn decode(bytes: &[u8]) -> Result<Record, DecodeError> {
        let mut r = Reader { bytes, pos: 0 };
        let magic = r.take(4, "magic")?;
        if magic != MAGIC {
            return Err(r.err_at(0, "magic", DecodeErrorKind::BadMagic));
        }
        let format = u16::from_le_bytes(r.array::<2>("format")?);
        if format != FORMAT_VERSION {
            return Err(r.err_at(4, "format", DecodeErrorKind::UnsupportedFormat(format)));
        }
        let body_len = u32::from_le_bytes(r.array::<4>("body_len")?) as usize;
        let stored = u32::from_le_bytes(r.array::<4>("crc32")?);
        let actual = bytes.len() - HEADER_LEN;
        if body_len != actual {
            return Err(r.err_at(
                6,
                "body_len",
                DecodeErrorKind::LengthMismatch {
                    declared: body_len,
                    actual,
                },
            ));
        }
        let computed = crc32fast::hash(&bytes[HEADER_LEN..]);
        if computed != stored {
            return Err(r.err_at(10, "crc32", DecodeErrorKind::Checksum { stored, computed }));
        }
        let serial = Serial(r.varint("serial")?);
        let version = r.varint("version")?;
        let legion = r.string("legion")?;
        let name = r.string("name")?;
        let n = r.count("interface.count")?;
        let mut interface = Vec::new();
        for _ in 0..n {
            let pname = r.string("interface.name")?;
            let tag_at = r.pos;
            let default = match r.u8("interface.type")? {
                0 => ParamValue::Bool(r.flag("interface.default")?),
                1 => ParamValue::Int(i64::from_le_bytes(r.array::<8>("interface.default")?)),
                2 => ParamValue::Float(r.f64("interface.default")?),
                3 => ParamValue::Text(r.string("interface.default")?),
                4 => ParamValue::Vec3([
                    r.f64("interface.default")?,
                    r.f64("interface.default")?,
                    r.f64("interface.default")?,
                ]),
                5 => ParamValue::Tabula(Serial(r.varint("interface.default")?)),
                t => return Err(r.err_at(tag_at, "interface.type", DecodeErrorKind::BadTag(t))),
            };
            let range = if r.flag("interface.range")? {
                Some((r.f64("interface.range.min")?, r.f64("interface.range.max")?))
            } else {
                None
            };
            let description = r.string("interface.description")?;
            interface.push(Param {
                name: pname,
                default,
                range,
                description,
            });
        }
        let procedural = if r.flag("procedural")? {
            let source_path = r.string("procedural.source_path")?;
            let source = r.string("procedural.source")?;
            let compiled = if r.flag("procedural.compiled")? {
                let compiler = r.string("procedural.compiler")?;
                let hash = r.array::<32>("procedural.hash")?;
                Some(Compiled { compiler, hash })
            } else {
                None
            };
            Some(Procedural {
                source_path,
                source,
                compiled,
            })
        } else {
            None
        };
        let n = r.count("data.count")?;
        let mut data = Vec::new();
        for _ in 0..n {
            let dname = r.string("data.name")?;
            let tag_at = r.pos;
            let tag = r.u8("data.kind")?;
            let kind = DataKind::from_tag(tag)
                .ok_or_else(|| r.err_at(tag_at, "data.kind", DecodeErrorKind::BadTag(tag)))?;
            let bytes = r.blob("data.bytes")?.to_vec();
            data.push(DataEntry {
                name: dname,
                kind,
                bytes,
            });
        }
        let n = r.count("references.count")?;
        let mut references = Vec::new();
        for _ in 0..n {
            let serial = Serial(r.varint("references.serial")?);
            let pinned = if r.flag("references.pinned")? {
                Some(r.varint("references.version")?)
            } else {
                None
            };
            references.push(Reference { serial, pinned });
        }
        if r.pos != bytes.len() {
            let left = bytes.len() - r.pos;
            return Err(r.err_at(r.pos, "end", DecodeErrorKind::TrailingBytes(left)));
        }
        Ok(Record {
            serial,
            version,
            legion,
            name,
            interface,
            procedural,
            data,
            references,
        })
    }
}

/// Why a record could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DecodeErrorKind {
    #[error("truncated: {needed} more byte(s) needed, {available} available")]
    Truncated { needed: usize, available: usize },
    #[error("bad magic (not a tabula record)")]
    BadMagic,
    #[error("unsupported format version {0} (this build reads version {FORMAT_VERSION})")]
    UnsupportedFormat(u16),
    #[error("body length {declared} does not match the {actual} byte(s) present")]
    LengthMismatch { declared: usize, actual: usize },
    #[error("checksum mismatch: stored {stored:#010x}, computed {computed:#010x}")]
    Checksum { stored: u32, computed: u32 },
    #[error("varint is not terminated")]
    VarintUnterminated,
    #[error("varint overflows 64 bits")]
    VarintOverflow,
    #[error("length {0} exceeds the bytes left")]
    LengthTooLarge(u64),
    #[error("invalid UTF-8")]
    BadUtf8,
    #[error("unknown tag {0}")]
    BadTag(u8),
    #[error("flag byte {0} is neither 0 nor 1")]
    BadFlag(u8),
    #[error("{0} byte(s) after the last field")]
    TrailingBytes(usize),
}

/// A decoding failure at a byte offset (from the start of the record) in a named field.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("record byte {offset}, field `{field}`: {kind}")]
pub struct DecodeError {
    pub offset: usize,
    pub field: &'static str,
    pub kind: DecodeErrorKind,
}

fn put_varint(out: &mut Vec<u8>, mut v: u64) {
    loop {
        let byte = (v & 0x7f) as u8;
        v >>= 7;
        if v == 0 {
            out.push(byte);
            return;
        }
        out.push(byte | 0x80);
    }
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    put_varint(out, s.len() as u64);
    out.extend_from_slice(s.as_bytes());
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn err_at(&self, offset: usize, field: &'static str, kind: DecodeErrorKind) -> DecodeError {
        DecodeError {
            offset,
            field,
            kind,
        }
    }

    fn take(&mut self, n: usize, field: &'static str) -> Result<&'a [u8], DecodeError> {
        let available = self.bytes.len() - self.pos;
        if n > available {
            return Err(self.err_at(
                self.pos,
                field,
                DecodeErrorKind::Truncated {
                    needed: n - available,
                    available,
                },
            ));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, field: &'static str) -> Result<[u8; N], DecodeError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, field)?);
        Ok(a)
    }

    fn u8(&mut self, field: &'static str) -> Result<u8, DecodeError> {
        Ok(self.take(1, field)?[0])
    }

    fn flag(&mut self, field: &'static str) -> Result<bool, DecodeError> {
        let at = self.pos;
        match self.u8(field)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(self.err_at(at, field, DecodeErrorKind::BadFlag(b))),
        }
    }

    fn f64(&mut self, field: &'static str) -> Result<f64, DecodeError> {
        Ok(f64::from_le_bytes(self.array::<8>(field)?))
    }

    fn varint(&mut self, field: &'static str) -> Result<u64, DecodeError> {
        let start = self.pos;
        let mut v: u64 = 0;
        for i in 0..10 {
            let Some(&b) = self.bytes.get(self.pos) else {
                return Err(self.err_at(start, field, DecodeErrorKind::VarintUnterminated));
            };
            self.pos += 1;
            let part = u64::from(b & 0x7f);
            if i == 9 && (part > 1 || b & 0x80 != 0) {
                return Err(self.err_at(start, field, DecodeErrorKind::VarintOverflow));
            }
            v |= part << (7 * i);
            if b & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err(self.err_at(start, field, DecodeErrorKind::VarintOverflow))
    }

    /// A length that must fit in the bytes left.
    fn len(&mut self, field: &'static str) -> Result<usize, DecodeError> {
        let at = self.pos;
        let n = self.varint(field)?;
        let left = (self.bytes.len() - self.pos) as u64;
        if n > left {
            return Err(self.err_at(at, field, DecodeErrorKind::LengthTooLarge(n)));
        }
        Ok(n as usize)
    }

    /// An element count: every element takes at least one byte, so it is bounded like a length.
    fn count(&mut self, field: &'static str) -> Result<usize, DecodeError> {
        self.len(field)
    }

    fn blob(&mut self, field: &'static str) -> Result<&'a [u8], DecodeError> {
        let n = self.len(field)?;
        self.take(n, field)
    }

    fn string(&mut self, field: &'static str) -> Result<String, DecodeError> {
        let at = self.pos;
        let b = self.blob(field)?;
        std::str::from_utf8(b)
            .map(str::to_string)
            .map_err(|_| self.err_at(at, field, DecodeErrorKind::BadUtf8))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn sample() -> Record {
        Record {
            serial: Serial(300_000),
            version: 7,
            legion: "vehicles".into(),
            name: "Truck".into(),
            interface: vec![
                Param {
                    name: "wheels".into(),
                    default: ParamValue::Int(6),
                    range: Some((4.0, 18.0)),
                    description: "number of wheels".into(),
                },
                Param {
                    name: "colour".into(),
                    default: ParamValue::Vec3([1.0, 0.5, 0.0]),
                    range: None,
                    description: String::new(),
                },
                Param {
                    name: "label".into(),
                    default: ParamValue::Text("Ultra".into()),
                    range: None,
                    description: "painted on the side".into(),
                },
                Param {
                    name: "loaded".into(),
                    default: ParamValue::Bool(true),
                    range: None,
                    description: String::new(),
                },
                Param {
                    name: "speed".into(),
                    default: ParamValue::Float(2.5),
                    range: Some((0.0, 30.0)),
                    description: String::new(),
                },
                Param {
                    name: "wheel".into(),
                    default: ParamValue::Tabula(Serial(42)),
                    range: None,
                    description: "which wheel".into(),
                },
            ],
            procedural: Some(Procedural {
                source_path: "vehicles/Truck.c".into(),
                source: "void _new_() {}\n".into(),
                compiled: Some(Compiled {
                    compiler: "psaltria 0.1.0".into(),
                    hash: [0xab; 32],
                }),
            }),
            data: vec![
                DataEntry {
                    name: "body.glb".into(),
                    kind: DataKind::Mesh,
                    bytes: vec![1, 2, 3, 4],
                },
                DataEntry {
                    name: "paint.png".into(),
                    kind: DataKind::Texture,
                    bytes: vec![9; 200],
                },
            ],
            references: vec![
                Reference {
                    serial: Serial(42),
                    pinned: None,
                },
                Reference {
                    serial: Serial(u64::MAX),
                    pinned: Some(3),
                },
            ],
        }
    }

    #[test]
    fn round_trip() {
        let r = sample();
        let bytes = r.encode();
        assert_eq!(&bytes[..4], b"UTAB");
        assert_eq!(Record::decode(&bytes), Ok(r));
        let empty = Record::new(Serial(1), "", "x");
        assert_eq!(Record::decode(&empty.encode()), Ok(empty));
    }

    #[test]
    fn every_truncation_is_an_error() {
        let bytes = sample().encode();
        for n in 0..bytes.len() {
            let err = Record::decode(&bytes[..n]).expect_err("truncated must fail");
            assert!(err.offset <= n, "{n}: {err}");
        }
    }

    #[test]
    fn every_corrupted_byte_is_an_error_and_body_bytes_fail_the_checksum() {
        let bytes = sample().encode();
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            let err = Record::decode(&b).expect_err("corrupt must fail");
            if i >= HEADER_LEN {
                assert!(
                    matches!(err.kind, DecodeErrorKind::Checksum { .. }),
                    "{i}: {err}"
                );
                assert_eq!((err.offset, err.field), (10, "crc32"));
            }
        }
    }

    /// Re-frames a hand-made body with a valid header, so body parsing errors are reached.
    fn framed(body: &[u8]) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(body.len() as u32).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(body).to_le_bytes());
        out.extend_from_slice(body);
        out
    }

    #[test]
    fn wrong_format_version_and_magic() {
        let mut b = sample().encode();
        b[4] = 2;
        let err = Record::decode(&b).expect_err("version");
        assert_eq!(err.kind, DecodeErrorKind::UnsupportedFormat(2));
        assert_eq!((err.offset, err.field), (4, "format"));
        b[0] = b'X';
        assert_eq!(
            Record::decode(&b).map_err(|e| e.kind),
            Err(DecodeErrorKind::BadMagic)
        );
        let mut b = sample().encode();
        b.push(0);
        let err = Record::decode(&b).expect_err("length");
        assert!(matches!(err.kind, DecodeErrorKind::LengthMismatch { .. }));
    }

    #[test]
    fn huge_and_unterminated_varints() {
        // An 11-byte varint serial.
        let mut body = vec![0xff; 10];
        body.push(0x01);
        let err = Record::decode(&framed(&body)).expect_err("huge");
        assert_eq!(err.kind, DecodeErrorKind::VarintOverflow);
        assert_eq!((err.offset, err.field), (HEADER_LEN, "serial"));
        // A 10-byte varint whose last group overflows 64 bits.
        let mut body = vec![0xff; 9];
        body.push(0x02);
        let err = Record::decode(&framed(&body)).expect_err("overflow");
        assert_eq!(err.kind, DecodeErrorKind::VarintOverflow);
        // Unterminated.
        let err = Record::decode(&framed(&[0x80, 0x80])).expect_err("unterminated");
        assert_eq!(err.kind, DecodeErrorKind::VarintUnterminated);
        // u64::MAX is fine as a serial.
        let r = Record::new(Serial(u64::MAX), "l", "n");
        assert_eq!(Record::decode(&r.encode()), Ok(r));
        // A huge length never allocates: serial 1, version 1, legion length 2^62.
        let mut body = vec![1, 1];
        put_varint(&mut body, 1 << 62);
        let err = Record::decode(&framed(&body)).expect_err("length");
        assert_eq!(err.kind, DecodeErrorKind::LengthTooLarge(1 << 62));
        assert_eq!((err.offset, err.field), (HEADER_LEN + 2, "legion"));
    }

    #[test]
    fn bad_tags_flags_utf8_and_trailing_bytes() {
        let ok = Record::new(Serial(5), "l", "n");
        let body = ok.encode()[HEADER_LEN..].to_vec();
        // body: serial, version, "l", "n", 0 params, procedural flag at index 7.
        let mut b = body.clone();
        b[7] = 2;
        let err = Record::decode(&framed(&b)).expect_err("flag");
        assert_eq!(err.kind, DecodeErrorKind::BadFlag(2));
        assert_eq!((err.offset, err.field), (HEADER_LEN + 7, "procedural"));
        let mut b = body.clone();
        b[3] = 0xff;
        let err = Record::decode(&framed(&b)).expect_err("utf8");
        assert_eq!((err.kind, err.field), (DecodeErrorKind::BadUtf8, "legion"));
        let mut b = body.clone();
        b.push(0);
        let err = Record::decode(&framed(&b)).expect_err("trailing");
        assert_eq!(err.kind, DecodeErrorKind::TrailingBytes(1));
        // One data item with kind tag 9.
        let mut b = body[..8].to_vec();
        b.extend_from_slice(&[1, 1, b'x', 9, 0, 0]);
        let err = Record::decode(&framed(&b)).expect_err("kind");
        assert_eq!(
            (err.kind, err.field),
            (DecodeErrorKind::BadTag(9), "data.kind")
        );
    }
}
