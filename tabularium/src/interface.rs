//! The Interface portion of a legion folder's tabula (seed T2): `Name.interface`, a TOML list of the
//! parameters an instancing tabula may set, each with a name, a default (its type), an optional
//! inclusive range and a description:
//!
//! ```toml
//! [[param]]
//! name = "size"            # a C identifier: the header defines UM_PARAM_<legion>_<Name>_size
//! default = 0.01           # bool, integer, float, string or [x, y, z]
//! range = [0.001, 1.0]     # numeric parameters only; the default must lie inside
//! description = "the brick's side (m)"
//! ```
//!
//! Errors name the file and the line of the parameter at fault.

use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::legion::LegionError;
use crate::record::{Param, ParamValue};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    param: Vec<Spanned<Entry>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    name: String,
    default: toml::Value,
    range: Option<[f64; 2]>,
    #[serde(default)]
    description: String,
}

/// The 1-based line of byte `at` of `text`.
fn line_of(text: &str, at: usize) -> usize {
    text.get(..at).map_or(1, |t| t.matches('\n').count() + 1)
}

/// Parses `Name.interface` (read from `path`).
pub fn parse(path: &Path, bytes: &[u8]) -> Result<Vec<Param>, LegionError> {
    let fail = |line: usize, what: String| LegionError::BadInterface {
        path: path.to_path_buf(),
        line,
        what,
    };
    let text = std::str::from_utf8(bytes).map_err(|e| fail(1, format!("not UTF-8: {e}")))?;
    let file: File = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        fail(line, e.message().to_string())
    })?;
    let mut out: Vec<Param> = Vec::new();
    for spanned in file.param {
        let line = line_of(text, spanned.span().start);
        let e = spanned.into_inner();
        let ok_name = e
            .name
            .starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
            && e.name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok_name {
            return Err(fail(
                line,
                format!("parameter name `{}` is not a C identifier", e.name),
            ));
        }
        if out.iter().any(|p| p.name == e.name) {
            return Err(fail(
                line,
                format!("parameter `{}` is declared twice", e.name),
            ));
        }
        let default = match &e.default {
            toml::Value::Boolean(b) => ParamValue::Bool(*b),
            toml::Value::Integer(i) => ParamValue::Int(*i),
            toml::Value::Float(f) if f.is_finite() => ParamValue::Float(*f),
            toml::Value::String(s) => ParamValue::Text(s.clone()),
            toml::Value::Array(a) if a.len() == 3 => {
                let v: Vec<f64> = a
                    .iter()
                    .filter_map(|x| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)))
                    .filter(|x| x.is_finite())
                    .collect();
                let [x, y, z] = v[..] else {
                    return Err(fail(
                        line,
                        format!("`{}`: a vec3 default is three finite numbers", e.name),
                    ));
                };
                ParamValue::Vec3([x, y, z])
            }
            other => {
                return Err(fail(
                    line,
                    format!(
                        "`{}`: the default {other} is not a bool, integer, finite float, string or [x, y, z]",
                        e.name
                    ),
                ));
            }
        };
        if let Some([lo, hi]) = e.range {
            let value = match default {
                ParamValue::Int(i) => i as f64,
                ParamValue::Float(f) => f,
                _ => {
                    return Err(fail(
                        line,
                        format!(
                            "`{}`: only integer and float parameters have a range",
                            e.name
                        ),
                    ));
                }
            };
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(fail(
                    line,
                    format!(
                        "`{}`: the range [{lo}, {hi}] is empty or not finite",
                        e.name
                    ),
                ));
            }
            if !(lo..=hi).contains(&value) {
                return Err(fail(
                    line,
                    format!(
                        "`{}`: the default {value} is outside its range [{lo}, {hi}]",
                        e.name
                    ),
                ));
            }
        }
        out.push(Param {
            name: e.name,
            default,
            range: e.range.map(|[a, b]| (a, b)),
            description: e.description,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A parameter as the tests compare it: name, default, range.
    type Expected<'a> = (&'a str, ParamValue, Option<(f64, f64)>);

    fn check(text: &str, expected: Result<Vec<Expected<'_>>, &str>) {
        let got = parse(Path::new("Box.interface"), text.as_bytes());
        match (got, expected) {
            (Ok(got), Ok(want)) => {
                let got: Vec<_> = got
                    .iter()
                    .map(|p| (p.name.as_str(), p.default.clone(), p.range))
                    .collect();
                assert_eq!(got, want);
            }
            (Err(e), Err(want)) => assert_eq!(e.to_string(), want),
            (got, want) => panic!("{text:?}: got {got:?}, want {want:?}"),
        }
    }

    #[test]
    fn interfaces_parse_and_bad_ones_name_the_line() {
        check(
            "[[param]]\nname = \"size\"\ndefault = 0.5\nrange = [0.1, 2]\ndescription = \"side\"\n\n[[param]]\nname = \"count\"\ndefault = 3\n",
            Ok(vec![
                ("size", ParamValue::Float(0.5), Some((0.1, 2.0))),
                ("count", ParamValue::Int(3), None),
            ]),
        );
        check(
            "[[param]]\nname = \"a\"\ndefault = 1.0\n\n[[param]]\nname = \"b\"\ndefault = 5.0\nrange = [0, 1]\n",
            Err("Box.interface:5: `b`: the default 5 is outside its range [0, 1]"),
        );
        check(
            "[[param]]\nname = \"2x\"\ndefault = 1\n",
            Err("Box.interface:1: parameter name `2x` is not a C identifier"),
        );
        check(
            "[[param]]\nname = \"a\"\ndefault = true\nrange = [0, 1]\n",
            Err("Box.interface:1: `a`: only integer and float parameters have a range"),
        );
        let bad = parse(
            Path::new("Box.interface"),
            b"[[param]]\nname = \"a\"\ndefault = \n",
        )
        .expect_err("syntax");
        assert!(bad.to_string().starts_with("Box.interface:3: "), "{bad}");
        let unknown = parse(
            Path::new("Box.interface"),
            b"[[param]]\nname = \"a\"\ndefault = 1\ncolour = 2\n",
        )
        .expect_err("unknown key");
        assert!(unknown.to_string().contains("colour"), "{unknown}");
    }
}
