//! The Ermes wire format: one versioned binary encoding for log files and transports.
//!
//! A stream is a header followed by records:
//!
//! ```text
//! header : b"ERMS" | version: u16 LE | reserved: u16 (0)
//! record : length: u32 LE | crc32(payload): u32 LE | payload: postcard(Envelope)
//! ```
//!
//! Every decoding failure names the byte offset and record index where it happened.
//!
//! Version 2 added the alpha mode to material descriptions (`MaterialDesc::alpha`). Version 3 added
//! point and spot lights (`LightDesc::Point`, `LightDesc::Spot`), fog nodes (`SgNodeKind::Fog`,
//! `SgNodeDesc::Fog`) and the multitexture combination of materials (`MaterialDesc::combine`).
//! Version 4 added the generation budget to the session's start mark, and texture projectors
//! (`SgNodeKind::Projector`, `SgNodeDesc::Projector`). Version 5 added shadowers
//! (`SgNodeKind::Shadower`, `SgNodeDesc::Shadower`). Version 6 added the shadow map's warp
//! (`ShadowerDesc::warp`). Version 8 added lighters (`SgNodeKind::Lighter`, `SgNodeDesc::Lighter`). Version 9 added a
//! lighter's bounces and its sky's horizon and ground colours. Version 10 added a lighter's longest
//! edge (`LighterDesc::max_edge`). Version 11 added the scale of a lighter's environment map
//! (`LighterDesc::environment_scale`). Version 12 added a texture's role
//! (`TextureDesc::role`: colour layer, normal, emissive or occlusion map) and lit vertex colours
//! (`MaterialDesc::lit_vertex_colors`). Version 13 added the metallic-roughness map
//! (`TextureRole::MetallicRoughness`). Version 14 added the topology of primitives
//! (`PrimitivesDesc::topology`: triangles, lines, points). Version 15 added the late join of a
//! served world (`SessionMark::Join`, `SessionMark::Joined`). Version 16 added visitors with
//! avatars of their own (`SessionMark::Visit` and `Leave`, `Join::avatar`, `Joined::avatar` and
//! `upto`: a late joiner's snapshot), and the Nucleus spread over processes
//! (`Subsystem::NucleusPart`, `Message::Part`, `SessionMark::Parts`, `PartLost` and `Hosting`).
//! Version 17 added a model's own tangents (`PrimitivesDesc::tangents`). Version 18 added a second
//! UV set (`PrimitivesDesc::uvs1`) and each texture's UV set and transform (`TextureDesc::uv`).
//! An older log is refused with a
//! version error rather than misread.

use std::io::{Read, Write};

use crate::message::Envelope;

pub const MAGIC: [u8; 4] = *b"ERMS";
pub const VERSION: u16 = 18;
pub const HEADER_LEN: usize = 8;
/// Records larger than this are refused (a corrupt length must not make the reader allocate gigabytes).
pub const MAX_RECORD_LEN: u32 = 256 << 20;

#[derive(Debug, thiserror::Error)]
pub enum WireError {
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    #[error("not an Ermes stream: bad magic at byte 0")]
    BadMagic,
    #[error(
        "Ermes stream version {found} is not supported (header byte 4; this build reads version {VERSION})"
    )]
    Version { found: u16 },
    #[error("truncated stream at byte {offset} (record {record}): {what}")]
    Truncated {
        offset: u64,
        record: u64,
        what: &'static str,
    },
    #[error(
        "record {record} at byte {offset} is {len} bytes, more than the limit of {MAX_RECORD_LEN}"
    )]
    TooLarge { offset: u64, record: u64, len: u32 },
    #[error(
        "checksum mismatch in record {record} at byte {offset}: stored {stored:08x}, computed {computed:08x}"
    )]
    Checksum {
        offset: u64,
        record: u64,
        stored: u32,
        computed: u32,
    },
    #[error("record {record} at byte {offset} does not decode: {source}")]
    Decode {
        offset: u64,
        record: u64,
        source: postcard::Error,
    },
    #[error("message does not encode: {0}")]
    Encode(postcard::Error),
}

/// Encodes one envelope as a record payload.
pub fn encode(envelope: &Envelope) -> Result<Vec<u8>, WireError> {
    postcard::to_stdvec(envelope).map_err(WireError::Encode)
}

/// One envelope as a stream of its own: the header (magic, version) and one record, so a transport
/// message is versioned and checksummed exactly as a log is.
pub fn encode_packet(envelope: &Envelope) -> Result<Vec<u8>, WireError> {
    let mut w = LogWriter::new(Vec::new())?;
    w.write(envelope)?;
    w.finish()
}

/// Reads a packet of [`encode_packet`]: exactly one record, nothing after it.
pub fn decode_packet(packet: &[u8]) -> Result<Envelope, WireError> {
    let mut r = LogReader::new(packet)?;
    let envelope = r.read()?.ok_or(WireError::Truncated {
        offset: packet.len() as u64,
        record: 0,
        what: "record header",
    })?;
    if r.offset != packet.len() as u64 {
        return Err(WireError::Truncated {
            offset: r.offset,
            record: 1,
            what: "end of packet (bytes after its one record)",
        });
    }
    Ok(envelope)
}

/// Writes a stream: the header once, then one record per envelope.
#[derive(Debug)]
pub struct LogWriter<W: Write> {
    out: W,
    records: u64,
}

impl<W: Write> LogWriter<W> {
    pub fn new(mut out: W) -> Result<Self, WireError> {
        let mut header = [0u8; HEADER_LEN];
        header[..4].copy_from_slice(&MAGIC);
        header[4..6].copy_from_slice(&VERSION.to_le_bytes());
        out.write_all(&header)?;
        Ok(LogWriter { out, records: 0 })
    }

    pub fn write(&mut self, envelope: &Envelope) -> Result<(), WireError> {
        let payload = encode(envelope)?;
        let len = u32::try_from(payload.len())
            .map_err(|_| WireError::Encode(postcard::Error::SerializeBufferFull))?;
        self.out.write_all(&len.to_le_bytes())?;
        self.out
            .write_all(&crc32fast::hash(&payload).to_le_bytes())?;
        self.out.write_all(&payload)?;
        self.records += 1;
        Ok(())
    }

    pub fn records(&self) -> u64 {
        self.records
    }

    pub fn finish(mut self) -> Result<W, WireError> {
        self.out.flush()?;
        Ok(self.out)
    }
}

/// Reads a stream written by [`LogWriter`].
#[derive(Debug)]
pub struct LogReader<R: Read> {
    input: R,
    offset: u64,
    record: u64,
}

impl<R: Read> LogReader<R> {
    pub fn new(mut input: R) -> Result<Self, WireError> {
        let mut header = [0u8; HEADER_LEN];
        let got = read_full(&mut input, &mut header)?;
        if got < 4 || header[..4] != MAGIC {
            return Err(WireError::BadMagic);
        }
        if got < HEADER_LEN {
            return Err(WireError::Truncated {
                offset: got as u64,
                record: 0,
                what: "header",
            });
        }
        let version = u16::from_le_bytes([header[4], header[5]]);
        if version != VERSION {
            return Err(WireError::Version { found: version });
        }
        Ok(LogReader {
            input,
            offset: HEADER_LEN as u64,
            record: 0,
        })
    }

    /// The next envelope, `Ok(None)` at a clean end of stream.
    pub fn read(&mut self) -> Result<Option<Envelope>, WireError> {
        let start = self.offset;
        let record = self.record;
        let mut head = [0u8; 8];
        let got = read_full(&mut self.input, &mut head)?;
        if got == 0 {
            return Ok(None);
        }
        if got < head.len() {
            return Err(WireError::Truncated {
                offset: start + got as u64,
                record,
                what: "record header",
            });
        }
        let len = u32::from_le_bytes([head[0], head[1], head[2], head[3]]);
        let stored = u32::from_le_bytes([head[4], head[5], head[6], head[7]]);
        if len > MAX_RECORD_LEN {
            return Err(WireError::TooLarge {
                offset: start,
                record,
                len,
            });
        }
        let mut payload = vec![0u8; len as usize];
        let got = read_full(&mut self.input, &mut payload)?;
        if got < payload.len() {
            return Err(WireError::Truncated {
                offset: start + 8 + got as u64,
                record,
                what: "record payload",
            });
        }
        let computed = crc32fast::hash(&payload);
        if computed != stored {
            return Err(WireError::Checksum {
                offset: start,
                record,
                stored,
                computed,
            });
        }
        let envelope = postcard::from_bytes(&payload).map_err(|source| WireError::Decode {
            offset: start,
            record,
            source,
        })?;
        self.offset = start + 8 + u64::from(len);
        self.record += 1;
        Ok(Some(envelope))
    }
}

impl<R: Read> Iterator for LogReader<R> {
    type Item = Result<Envelope, WireError>;

    fn next(&mut self) -> Option<Self::Item> {
        self.read().transpose()
    }
}

fn read_full(input: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match input.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::address::{Address, Subsystem};
    use crate::message::{Message, Tick};
    use crate::scene::{NodeId, SgMessage, SgNodeKind};

    fn sample() -> Vec<Envelope> {
        let n = Address::Subsystem(Subsystem::Nucleus);
        let s = Address::Subsystem(Subsystem::Specus);
        vec![
            Envelope {
                seq: 0,
                from: n,
                to: s,
                body: Message::Tick(Tick {
                    frame: 0,
                    time_s: 0.0,
                }),
            },
            Envelope {
                seq: 1,
                from: n,
                to: s,
                body: Message::Sg(SgMessage::CreateSgNode {
                    id: NodeId(4),
                    kind: SgNodeKind::Mesh,
                }),
            },
        ]
    }

    fn write_all(envs: &[Envelope]) -> Vec<u8> {
        let mut w = LogWriter::new(Vec::new()).expect("header");
        for e in envs {
            w.write(e).expect("encode");
        }
        w.finish().expect("flush")
    }

    #[test]
    fn round_trip() {
        let bytes = write_all(&sample());
        let back: Vec<Envelope> = LogReader::new(&bytes[..])
            .expect("header")
            .collect::<Result<_, _>>()
            .expect("records");
        assert_eq!(back, sample());
    }

    /// The descriptions added in version 3 survive the round trip.
    #[test]
    fn lights_and_fog_round_trip() {
        use crate::scene::{FogDesc, FogMode, LightDesc, SgNodeDesc};
        let descs = [
            SgNodeDesc::Light(LightDesc::Point {
                position: [1.5e11, -2.0, 3.25],
                color: [1.0, 0.5, 0.25],
                attenuation: [1.0, 0.1, 0.01],
            }),
            SgNodeDesc::Light(LightDesc::Spot {
                position: [0.0, 0.0, 10.0],
                direction: [0.0, 0.0, -1.0],
                color: [1.0; 3],
                cutoff_deg: 30.0,
                exponent: 8.0,
                attenuation: [1.0, 0.0, 0.0],
            }),
            SgNodeDesc::Fog(FogDesc {
                mode: FogMode::Exp2 { density: 0.05 },
                color: [0.5; 3],
            }),
        ];
        let envs: Vec<Envelope> = descs
            .into_iter()
            .enumerate()
            .map(|(i, d)| Envelope {
                seq: i as u64,
                from: Address::Subsystem(Subsystem::Nucleus),
                to: Address::Subsystem(Subsystem::Specus),
                body: Message::Sg(SgMessage::SetSgNode {
                    id: NodeId(i as u32 + 1),
                    desc: Box::new(d),
                }),
            })
            .collect();
        let bytes = write_all(&envs);
        assert_eq!(u16::from_le_bytes([bytes[4], bytes[5]]), VERSION);
        let back: Vec<Envelope> = LogReader::new(&bytes[..])
            .expect("header")
            .collect::<Result<_, _>>()
            .expect("records");
        assert_eq!(back, envs);
    }

    #[test]
    fn every_truncation_is_an_error_with_an_offset() {
        let bytes = write_all(&sample());
        for cut in 0..bytes.len() {
            let r = LogReader::new(&bytes[..cut]).and_then(|r| r.collect::<Result<Vec<_>, _>>());
            let clean_end = cut == HEADER_LEN || {
                // a cut exactly between records is a clean (shorter) stream
                let first = HEADER_LEN + 8 + encode(&sample()[0]).expect("encode").len();
                cut == first
            };
            if clean_end {
                assert!(r.is_ok(), "cut at {cut}");
            } else {
                assert!(r.is_err(), "cut at {cut} was accepted");
            }
        }
    }

    #[test]
    fn corruption_is_caught_by_the_checksum() {
        let mut bytes = write_all(&sample());
        let last = bytes.len() - 1;
        bytes[last] ^= 0x40;
        let err = LogReader::new(&bytes[..])
            .expect("header")
            .nth(1)
            .expect("record")
            .expect_err("crc");
        assert!(
            matches!(err, WireError::Checksum { record: 1, .. }),
            "{err}"
        );
    }

    #[test]
    fn wrong_version_and_magic() {
        let mut bytes = write_all(&sample());
        let older = (VERSION - 1).to_le_bytes();
        bytes[4..6].copy_from_slice(&older);
        assert!(matches!(
            LogReader::new(&bytes[..]),
            Err(WireError::Version { found }) if found == VERSION - 1
        ));
        bytes[0] = b'X';
        assert!(matches!(
            LogReader::new(&bytes[..]),
            Err(WireError::BadMagic)
        ));
    }
}
