//! Small pieces of Carmina C generation: number literals that round-trip exactly, names made into C
//! identifiers, and text made safe inside comments.

/// An `f64` as a C double literal that reads back as the same value (Rust prints the shortest
/// round-tripping form). Non-finite values never reach here: the importer rejects them.
pub fn f64_lit(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// An `f32` as a C literal in its shortest form (`0.01`, not `0.009999999776482582`); a parameter of
/// type `f32` gets the same value back.
pub fn f32_lit(v: f32) -> String {
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// `name` as a C identifier fragment: ASCII letters, digits and `_` kept, anything else `_`, at most
/// `max` characters.
pub fn identifier(name: &str, max: usize) -> String {
    name.chars()
        .take(max)
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}

/// Whether `s` is a C identifier.
pub fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A model's name as a legion name: its identifier form, prefixed with `m_` when it would start
/// with a digit, `model` when nothing is left.
pub fn legion_name(stem: &str) -> String {
    let id = identifier(stem, 48);
    match id.chars().next() {
        None => "model".into(),
        Some(c) if c.is_ascii_digit() => format!("m_{id}"),
        Some(_) => id,
    }
}

/// `text` quoted for a C comment: printable ASCII only, no comment terminator, at most 60 characters.
pub fn text_comment(text: &str) -> String {
    let clean: String = text
        .chars()
        .take(60)
        .map(|c| {
            if c.is_ascii_graphic() || c == ' ' {
                c
            } else {
                '?'
            }
        })
        .collect();
    format!("\"{}\"", clean.replace("*/", "*_/").replace("/*", "/_*"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_round_trip() {
        for v in [
            0.0,
            -0.0,
            1.0,
            -2.5,
            0.1,
            1e-7,
            1.5e300,
            123456789.0,
            f64::from(0.7f32),
        ] {
            let s = f64_lit(v);
            assert!(s.contains('.') || s.contains('e'), "{s}");
            assert_eq!(s.parse::<f64>().ok(), Some(v), "{s}");
        }
        assert_eq!(f32_lit(0.5), "0.5");
        assert_eq!(f32_lit(0.01), "0.01");
        for v in [
            0.01f32,
            0.9668273,
            1.0 / 3.0,
            7.0e-39,
            3.4e38,
            0.1,
            0.2,
            0.3,
        ] {
            let s = f32_lit(v);
            assert_eq!(s.parse::<f64>().map(|d| d as f32).ok(), Some(v), "{s}");
        }
    }

    #[test]
    fn names_become_identifiers_and_comments_stay_closed() {
        assert_eq!(identifier("Bézier Curve.001", 40), "B_zier_Curve_001");
        assert_eq!(legion_name("3d-model"), "m_3d_model");
        assert_eq!(legion_name(""), "model");
        assert!(is_identifier(&legion_name("Flight Helmet")));
        assert_eq!(text_comment("a */ b\n"), "\"a *_/ b?\"");
    }
}
