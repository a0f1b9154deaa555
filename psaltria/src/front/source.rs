//! Source files, positions and the diagnostic collector shared by all front-end passes.

use crate::error::{CompileErrors, Diagnostic};

/// A position: file index into the [`SourceMap`], 1-based line and column.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Pos {
    /// Index of the file in the source map.
    pub file: u32,
    /// 1-based line.
    pub line: u32,
    /// 1-based column.
    pub col: u32,
}

/// All files seen by a compilation.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<(String, String)>,
}

impl SourceMap {
    /// Adds a file and returns its index.
    pub fn add(&mut self, name: &str, text: &str) -> u32 {
        self.files.push((name.to_string(), text.to_string()));
        (self.files.len() - 1) as u32
    }
    /// Display name of file `id`.
    pub fn name(&self, id: u32) -> &str {
        self.files
            .get(id as usize)
            .map(|f| f.0.as_str())
            .unwrap_or("<unknown>")
    }
    /// Total bytes of source text held.
    pub fn total_bytes(&self) -> usize {
        self.files.iter().map(|f| f.1.len()).sum()
    }
    /// Source line + caret line for a position.
    pub fn excerpt(&self, pos: Pos) -> String {
        let Some((_, text)) = self.files.get(pos.file as usize) else {
            return String::new();
        };
        let Some(line) = text.split('\n').nth(pos.line.saturating_sub(1) as usize) else {
            return String::new();
        };
        let line = line.trim_end_matches('\r');
        let num = pos.line.to_string();
        let pad = " ".repeat(num.len());
        let caret_pad: String = line
            .bytes()
            .take(pos.col.saturating_sub(1) as usize)
            .map(|b| if b == b'\t' { '\t' } else { ' ' })
            .collect();
        format!(" {num} | {line}\n {pad} | {caret_pad}^")
    }
}

/// Collects diagnostics from all passes.
#[derive(Debug, Default)]
pub struct Diags {
    /// Files of the compilation.
    pub sources: SourceMap,
    list: Vec<Diagnostic>,
    /// Maximum diagnostics kept.
    pub max: usize,
}

impl Diags {
    /// Records an error at `pos`.
    pub fn error(&mut self, pos: Pos, message: impl Into<String>) {
        if self.list.len() >= self.max.max(1) {
            return;
        }
        let message = message.into();
        if self.list.iter().any(|d| {
            d.line == pos.line
                && d.col == pos.col
                && d.message == message
                && d.file == self.sources.name(pos.file)
        }) {
            return;
        }
        self.list.push(Diagnostic {
            file: self.sources.name(pos.file).to_string(),
            line: pos.line,
            col: pos.col,
            message,
            excerpt: self.sources.excerpt(pos),
        });
    }
    /// Whether any error was recorded.
    pub fn has_errors(&self) -> bool {
        !self.list.is_empty()
    }
    /// Whether the error cap was reached.
    pub fn full(&self) -> bool {
        self.list.len() >= self.max.max(1)
    }
    /// Converts the collected errors.
    pub fn into_errors(self) -> CompileErrors {
        CompileErrors {
            diagnostics: self.list,
        }
    }
}
