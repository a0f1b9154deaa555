//! Input scripts for `play --input FILE`: timed key and pointer events, fed to the Nucleus as tunnel
//! input and recorded like every other input, so `replay` repeats them.
//!
//! The format, one event per line (blank lines and `#` comments are ignored):
//!
//! ```text
//! # FRAME key CODE down|up          a key (CODE: the key's code, e.g. 32 for space)
//! # FRAME pointer X Y BUTTONS       the pointer at pixel (X, Y), BUTTONS pressed as bits
//! 0 key 87 down
//! 12 key 87 up
//! 5 pointer 320.5 240 1
//! ```
//!
//! An event of frame `F` is delivered after frame `F`'s tick (its messages applied), before the frame
//! is rendered, in the order of the file. A line that does not parse is an error naming the file,
//! the line and what is wrong; nothing is played then.

use std::path::Path;

use ermes::TunnelInput;

/// One scripted event.
#[derive(Debug, Clone, PartialEq)]
pub struct InputAt {
    pub frame: u64,
    pub input: TunnelInput,
}

/// Why a script could not be read.
#[derive(Debug, thiserror::Error)]
pub enum InputScriptError {
    #[error("{path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}:{line}: {what} (in `{text}`)")]
    Line {
        path: String,
        line: usize,
        what: String,
        text: String,
    },
}

/// Reads the script at `path`.
pub fn load(path: &Path) -> Result<Vec<InputAt>, InputScriptError> {
    let text = std::fs::read_to_string(path).map_err(|source| InputScriptError::Read {
        path: path.display().to_string(),
        source,
    })?;
    parse(&text, &path.display().to_string())
}

/// Parses a script; `path` names it in errors.
pub fn parse(text: &str, path: &str) -> Result<Vec<InputAt>, InputScriptError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fail = |what: String| InputScriptError::Line {
            path: path.to_string(),
            line: i + 1,
            what,
            text: raw.trim().to_string(),
        };
        out.push(event(line).map_err(fail)?);
    }
    Ok(out)
}

fn event(line: &str) -> Result<InputAt, String> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let frame = words
        .first()
        .ok_or("empty event")?
        .parse::<u64>()
        .map_err(|e| format!("the frame `{}` is not a frame number: {e}", words[0]))?;
    let number = |k: usize, what: &str| -> Result<f64, String> {
        let w = words.get(k).ok_or(format!("{what} is missing"))?;
        let v = w
            .parse::<f64>()
            .map_err(|e| format!("{what} `{w}` is not a number: {e}"))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("{what} `{w}` is not finite"))
        }
    };
    let whole = |k: usize, what: &str| -> Result<u32, String> {
        let w = words.get(k).ok_or(format!("{what} is missing"))?;
        w.parse::<u32>()
            .map_err(|e| format!("{what} `{w}` is not a whole number: {e}"))
    };
    let (input, arity) = match words.get(1).copied() {
        Some("key") => {
            let pressed = match words.get(3).copied() {
                Some("down") => true,
                Some("up") => false,
                Some(w) => return Err(format!("a key is `down` or `up`, not `{w}`")),
                None => return Err("a key event needs `down` or `up`".into()),
            };
            (
                TunnelInput::Key {
                    code: whole(2, "the key code")?,
                    pressed,
                },
                4,
            )
        }
        Some("pointer") => (
            TunnelInput::Pointer {
                x: number(2, "the pointer's x")? as f32,
                y: number(3, "the pointer's y")? as f32,
                buttons: whole(4, "the buttons")?,
            },
            5,
        ),
        Some(w) => return Err(format!("`{w}` is not an event: give `key` or `pointer`")),
        None => return Err("the event is missing after the frame".into()),
    };
    if words.len() > arity {
        return Err(format!("unexpected `{}` after the event", words[arity]));
    }
    Ok(InputAt { frame, input })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(text: &str, expected: Result<Vec<InputAt>, &str>) {
        match (parse(text, "s.input"), expected) {
            (Ok(got), Ok(want)) => assert_eq!(got, want),
            (Err(e), Err(want)) => assert_eq!(e.to_string(), want),
            (got, want) => panic!("{text:?}: got {got:?}, want {want:?}"),
        }
    }

    #[test]
    fn scripts_parse_and_bad_lines_name_the_line() {
        check(
            "# a tour\n0 key 87 down\n\n3 pointer 10.5 20 1  # click\n7 key 87 up\n",
            Ok(vec![
                InputAt {
                    frame: 0,
                    input: TunnelInput::Key {
                        code: 87,
                        pressed: true,
                    },
                },
                InputAt {
                    frame: 3,
                    input: TunnelInput::Pointer {
                        x: 10.5,
                        y: 20.0,
                        buttons: 1,
                    },
                },
                InputAt {
                    frame: 7,
                    input: TunnelInput::Key {
                        code: 87,
                        pressed: false,
                    },
                },
            ]),
        );
        check(
            "0 key 87 down\nx key 1 up\n",
            Err(
                "s.input:2: the frame `x` is not a frame number: invalid digit found in string (in `x key 1 up`)",
            ),
        );
        check(
            "1 key 87 sideways",
            Err("s.input:1: a key is `down` or `up`, not `sideways` (in `1 key 87 sideways`)"),
        );
        check(
            "1 pointer 3 nan 0",
            Err("s.input:1: the pointer's y `nan` is not finite (in `1 pointer 3 nan 0`)"),
        );
        check(
            "1 jump",
            Err("s.input:1: `jump` is not an event: give `key` or `pointer` (in `1 jump`)"),
        );
        check(
            "1 key 4 up extra",
            Err("s.input:1: unexpected `extra` after the event (in `1 key 4 up extra`)"),
        );
        check(
            "1 pointer 3",
            Err("s.input:1: the pointer's y is missing (in `1 pointer 3`)"),
        );
    }
}
