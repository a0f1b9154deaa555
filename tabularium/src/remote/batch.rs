//! The batch exchange of the Primum Tabularium: many records in one request and one answer, so a
//! client walking a world's references pays one round trip per level of the walk rather than one
//! per record.
//!
//! The request is `POST /v1/batch` with a JSON body
//! `{"records": [{"serial": 12, "version": 3}, {"serial": 40, "version": null}, ...]}` (`null`: the
//! latest), at most [`MAX_ITEMS`] entries and [`MAX_REQUEST_BYTES`] bytes; anything else is `400`
//! with a line saying why. The answer is `200`, `content-type: application/x-tabula-batch`,
//! `cache-control: no-store`, a binary body of little-endian integers:
//!
//! ```text
//! "TABB"  u32 format (2)  u32 count
//! count x { u64 serial  u64 asked (0: latest)  u8 found (0 or 1)
//!           found: u64 version  u32 CRC-32 of the record  u64 length  [length] record }
//! ```
//!
//! one entry per requested item, in the request's order, each record exactly as stored. A client
//! checks every record as it checks a single one (decoding, serial and version), its CRC-32 where
//! a single record's SHA-256 is checked. The CRC is what a transport check needs — the digest
//! comes from the same server as the bytes, so it proves nothing more — and it costs a tenth of
//! hashing the record on both sides (format 1 carried a SHA-256: 28 % of a 2 000-record walk's
//! time). The single records' SHA-256 stays their strong `ETag`, which caches validate. The
//! single-record `GET`s stay the cacheable path: a batch answer is never cached, so a client behind
//! a reverse cache falls back to them when the batch cannot be had (see [`super::client`]).

use crate::serial::Serial;

/// The most items of one batch request.
pub const MAX_ITEMS: usize = 1024;
/// The largest batch request body, in bytes.
pub const MAX_REQUEST_BYTES: usize = 256 * 1024;
/// The answer's content type.
pub const CONTENT_TYPE: &str = "application/x-tabula-batch";
/// The answer's first bytes.
const MAGIC: &[u8; 4] = b"TABB";
const FORMAT: u32 = 2;

/// One item of a batch: a serial and a version, `None` for the latest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct BatchItem {
    pub serial: Serial,
    pub pin: Option<u64>,
}

/// The request body for `items`.
pub(crate) fn request_body(items: &[BatchItem]) -> Vec<u8> {
    let records: Vec<serde_json::Value> = items
        .iter()
        .map(|i| serde_json::json!({"serial": i.serial.0, "version": i.pin}))
        .collect();
    serde_json::json!({ "records": records })
        .to_string()
        .into_bytes()
}

/// Parses a request body; the error says what is wrong, naming the item.
pub(crate) fn parse_request(body: &[u8]) -> Result<Vec<BatchItem>, String> {
    let value: serde_json::Value =
        serde_json::from_slice(body).map_err(|e| format!("the batch is not JSON: {e}"))?;
    let list = value
        .get("records")
        .and_then(|r| r.as_array())
        .ok_or("the batch has no `records` array")?;
    if list.len() > MAX_ITEMS {
        return Err(format!(
            "the batch asks for {} records, more than {MAX_ITEMS}",
            list.len()
        ));
    }
    list.iter()
        .enumerate()
        .map(|(i, item)| {
            let serial = item
                .get("serial")
                .and_then(|s| s.as_u64())
                .ok_or_else(|| format!("records[{i}]: `serial` is not a number"))?;
            let pin = match item.get("version") {
                None | Some(serde_json::Value::Null) => None,
                Some(v) => match v.as_u64() {
                    Some(v) if v > 0 => Some(v),
                    _ => {
                        return Err(format!(
                            "records[{i}]: `version` is not a positive number or null"
                        ));
                    }
                },
            };
            Ok(BatchItem {
                serial: Serial(serial),
                pin,
            })
        })
        .collect()
}

/// Writes an answer.
pub(crate) struct Writer {
    out: Vec<u8>,
}

impl Writer {
    pub fn new(count: usize) -> Writer {
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT.to_le_bytes());
        out.extend_from_slice(&(count as u32).to_le_bytes());
        Writer { out }
    }

    /// The entry of `serial` asked at `pin`: its version and stored bytes, or `None` when absent.
    pub fn push(&mut self, serial: Serial, pin: Option<u64>, found: Option<(u64, &[u8])>) {
        self.out.extend_from_slice(&serial.0.to_le_bytes());
        self.out.extend_from_slice(&pin.unwrap_or(0).to_le_bytes());
        match found {
            None => self.out.push(0),
            Some((version, bytes)) => {
                self.out.push(1);
                self.out.extend_from_slice(&version.to_le_bytes());
                self.out
                    .extend_from_slice(&crc32fast::hash(bytes).to_le_bytes());
                self.out
                    .extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                self.out.extend_from_slice(bytes);
            }
        }
    }

    pub fn finish(self) -> Vec<u8> {
        self.out
    }
}

/// One entry of an answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Entry<'a> {
    pub serial: Serial,
    pub pin: Option<u64>,
    /// The version, the CRC-32 the server computed, and the record's bytes.
    pub found: Option<(u64, u32, &'a [u8])>,
}

/// Reads an answer that must hold exactly `expected` entries; the error names the byte offset.
pub(crate) fn read_answer(body: &[u8], expected: usize) -> Result<Vec<Entry<'_>>, String> {
    let mut r = Cursor { body, at: 0 };
    if r.take(4)? != MAGIC {
        return Err("the answer does not start with `TABB`".into());
    }
    let format = r.u32()?;
    if format != FORMAT {
        return Err(format!("the answer is format {format}, not {FORMAT}"));
    }
    let count = r.u32()? as usize;
    if count != expected {
        return Err(format!(
            "the answer holds {count} entries for {expected} asked"
        ));
    }
    let mut entries = Vec::with_capacity(count);
    for _ in 0..count {
        let serial = Serial(r.u64()?);
        let pin = Some(r.u64()?).filter(|&v| v != 0);
        let found = match r.take(1)?[0] {
            0 => None,
            1 => {
                let version = r.u64()?;
                let crc = r.u32()?;
                let len = r.u64()?;
                let len = usize::try_from(len)
                    .map_err(|_| format!("a length of {len} bytes at byte {}", r.at))?;
                Some((version, crc, r.take(len)?))
            }
            b => return Err(format!("found flag {b} at byte {}", r.at - 1)),
        };
        entries.push(Entry { serial, pin, found });
    }
    if r.at != body.len() {
        return Err(format!(
            "{} bytes after the last entry (byte {})",
            body.len() - r.at,
            r.at
        ));
    }
    Ok(entries)
}

struct Cursor<'a> {
    body: &'a [u8],
    at: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.body.len())
            .ok_or_else(|| {
                format!(
                    "the answer ends at byte {} inside a {n}-byte field at byte {}",
                    self.body.len(),
                    self.at
                )
            })?;
        let out = &self.body[self.at..end];
        self.at = end;
        Ok(out)
    }

    fn u32(&mut self) -> Result<u32, String> {
        let mut b = [0u8; 4];
        b.copy_from_slice(self.take(4)?);
        Ok(u32::from_le_bytes(b))
    }

    fn u64(&mut self) -> Result<u64, String> {
        let mut b = [0u8; 8];
        b.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_answer_reads_back_and_damage_is_named() {
        let items = [
            BatchItem {
                serial: Serial(7),
                pin: Some(2),
            },
            BatchItem {
                serial: Serial(9),
                pin: None,
            },
        ];
        let parsed = parse_request(&request_body(&items)).expect("parses");
        assert_eq!(parsed, items);
        let mut w = Writer::new(2);
        w.push(Serial(7), Some(2), Some((2, b"seven")));
        w.push(Serial(9), None, None);
        let body = w.finish();
        let entries = read_answer(&body, 2).expect("reads");
        assert_eq!(entries[0].serial, Serial(7));
        assert_eq!(entries[0].pin, Some(2));
        let (v, crc, bytes) = entries[0].found.expect("found");
        assert_eq!((v, bytes), (2, &b"seven"[..]));
        assert_eq!(crc, crc32fast::hash(b"seven"));
        assert_eq!(entries[1].found, None);
        // Every truncation is an error naming where the answer ends, never a panic.
        for cut in 0..body.len() {
            let e = read_answer(&body[..cut], 2).expect_err("truncated");
            assert!(e.contains("byte") || e.contains("TABB"), "{cut}: {e}");
        }
        assert!(read_answer(&body, 3).is_err());
        let mut extra = body.clone();
        extra.push(0);
        assert!(
            read_answer(&extra, 2)
                .expect_err("trailing")
                .contains("after")
        );
        // A length field that claims more than there is.
        let mut huge = Writer::new(1);
        huge.push(Serial(1), None, Some((1, b"x")));
        let mut huge = huge.finish();
        let len_at = 12 + 8 + 8 + 1 + 8 + 4;
        huge[len_at..len_at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(read_answer(&huge, 1).is_err());
    }

    #[test]
    fn bad_requests_are_refused_naming_the_item() {
        for (body, says) in [
            (&b"nope"[..], "not JSON"),
            (br#"{"x": 1}"#, "no `records`"),
            (br#"{"records": [{"serial": "a"}]}"#, "records[0]"),
            (
                br#"{"records": [{"serial": 1}, {"serial": 2, "version": 0}]}"#,
                "records[1]",
            ),
        ] {
            let e = parse_request(body).expect_err("refused");
            assert!(e.contains(says), "{e}");
        }
        let many: Vec<BatchItem> = (0..MAX_ITEMS as u64 + 1)
            .map(|s| BatchItem {
                serial: Serial(s),
                pin: None,
            })
            .collect();
        assert!(parse_request(&request_body(&many)).is_err());
    }
}
