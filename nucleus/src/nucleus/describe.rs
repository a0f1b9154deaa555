//! What a running tabula is, for the viewer's inspector: `DescribeTabula` (usually after a pick
//! named the instance) is answered with a `TabulaDescription` — the record's legion, name, serial and
//! version, the comment its Carmina source opens with, its cellula, its parent instance, and the
//! values its parameters took when it was instanced (Interface parameters by their declared names,
//! the seed's shared ones by their `UM_VB_MESS_*` constants).

use ermes::{ParamReading, ParamScalar, TabulaDescription};
use tabularium::record::ParamValue as Declared;
use tabularium::tabula::PARAM_ID_BASE;

use super::*;
use crate::ali::ParamValue;

impl Nucleus {
    /// Answers `DescribeTabula { tabula, .. }`: the description of a running instance, or an error
    /// naming it when there is no such instance (never started, or deleted).
    pub fn describe(&self, tabula: InstanceId) -> Result<Message, NucleusError> {
        let inst = self
            .instances
            .iter()
            .find(|i| i.id == tabula && !self.state.deleted.contains(&i.id.0))
            .ok_or(NucleusError::UnknownInstance(tabula))?;
        let record = self
            .tabularium
            .get(inst.serial)
            .ok_or(NucleusError::UnknownSerial(inst.serial))?;
        let mut params: Vec<ParamReading> = inst
            .params
            .iter()
            .map(|(&id, value)| {
                let value = match *value {
                    ParamValue::Float(f) => ParamScalar::Float(f),
                    ParamValue::Int(i) => ParamScalar::Int(i),
                };
                let (name, description) = match id.checked_sub(PARAM_ID_BASE) {
                    Some(k) => record.interface.get(k as usize).map_or_else(
                        || (format!("parameter {id}"), String::new()),
                        |p| (p.name.clone(), p.description.clone()),
                    ),
                    None => shared_param(id),
                };
                ParamReading {
                    id,
                    name,
                    value,
                    description,
                }
            })
            .collect();
        // Text and vec3 parameters hold their declared defaults (Carmina cannot set them).
        for (k, p) in record.interface.iter().enumerate() {
            let text = match &p.default {
                Declared::Text(t) => format!("{t:?}"),
                Declared::Vec3(v) => format!("({}, {}, {})", v[0], v[1], v[2]),
                _ => continue,
            };
            params.push(ParamReading {
                id: PARAM_ID_BASE + k as u32,
                name: p.name.clone(),
                value: ParamScalar::Declared(text),
                description: p.description.clone(),
            });
        }
        params.sort_by_key(|p| p.id);
        let description = record
            .procedural
            .as_ref()
            .map(|(_, source)| leading_comment(source))
            .unwrap_or_default();
        Ok(Message::TabulaDescription(Box::new(TabulaDescription {
            tabula,
            serial: record.serial.0,
            version: record.version,
            legion: record.legion.clone(),
            name: record.name.clone(),
            description,
            cellula: inst.cellula_group,
            parent: inst.parent.map(|p| self.instances[p].id),
            params,
        })))
    }
}

/// The constant name and meaning of a shared parameter id (`UM_VB_MESS_*`), as `ali.h` gives them.
fn shared_param(id: u32) -> (String, String) {
    crate::ali::ALI_CONSTANTS
        .iter()
        .find(|(name, value, _)| name.starts_with("UM_VB_MESS_") && value.parse() == Ok(id))
        .map_or_else(
            || (format!("parameter {id}"), String::new()),
            |(name, _, doc)| {
                let doc = doc.strip_prefix("parameter: ").unwrap_or(doc);
                (name.to_string(), doc.to_string())
            },
        )
}

/// The comment a C source opens with (a `/* … */` block or a run of `//` lines), without its
/// markers and leading ` * `, lines joined as written; empty when the source opens with code.
pub(crate) fn leading_comment(source: &str) -> String {
    let text = source.trim_start();
    let lines: Vec<&str> = if let Some(rest) = text.strip_prefix("/*") {
        let body = rest.split_once("*/").map_or(rest, |(b, _)| b);
        body.lines()
            .map(|l| {
                let t = l.trim();
                t.strip_prefix('*').map_or(t, str::trim_start)
            })
            .collect()
    } else {
        text.lines()
            .map_while(|l| l.trim().strip_prefix("//"))
            .map(str::trim)
            .collect()
    };
    lines
        .iter()
        .skip_while(|l| l.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join("\n")
        .trim_end()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::leading_comment;

    fn check(source: &str, expected: &str) {
        assert_eq!(leading_comment(source), expected, "{source:?}");
    }

    #[test]
    fn the_opening_comment_is_the_description() {
        check(
            "/*\n * Box: a box.\n * Two lines.\n */\nint x;",
            "Box: a box.\nTwo lines.",
        );
        check("/* one line */ void f();", "one line");
        check(
            "// first\n// second\nvoid f();\n// not this",
            "first\nsecond",
        );
        check("void f(); /* later */", "");
        check("", "");
        check("/* never closed\n * still read", "never closed\nstill read");
    }
}
