//! The line reading both formats share: `value  Name  description` lines, found by name, and
//! numeric rows.

use crate::import::ImportError;

/// A file's lines, numbered from 1.
pub struct Lines<'a> {
    /// The field that held the file.
    pub file: &'static str,
    lines: Vec<&'a str>,
}

impl<'a> Lines<'a> {
    /// The lines of `text`.
    pub fn new(file: &'static str, text: &'a str) -> Self {
        Self {
            file,
            lines: text.lines().collect(),
        }
    }

    /// An error at line `line` (1-based).
    pub fn error(&self, line: usize, message: impl Into<String>) -> ImportError {
        ImportError {
            file: self.file,
            line,
            message: message.into(),
        }
    }

    /// The line `(number, text)` whose second word is `name` (a `value  Name  …` line), or
    /// whose first word is `name` followed by `:` (BModes' `romg:`), case-insensitive.
    pub fn find(&self, names: &[&str]) -> Option<(usize, &'a str)> {
        self.lines.iter().enumerate().find_map(|(i, line)| {
            let mut words = line.split_whitespace();
            let (_, second) = (words.next()?, words.next()?);
            let second = second.trim_end_matches(':');
            names
                .iter()
                .any(|n| n.eq_ignore_ascii_case(second))
                .then_some((i + 1, *line))
        })
    }

    /// The number before `name`: required.
    pub fn number(&self, names: &[&str]) -> Result<(usize, f64), ImportError> {
        let (line, text) = self.find(names).ok_or_else(|| {
            self.error(
                0,
                format!(
                    "no line gives {} (`value  {}  description`)",
                    names[0], names[0]
                ),
            )
        })?;
        let word = text.split_whitespace().next().unwrap_or("");
        let value = parse(word).ok_or_else(|| {
            self.error(
                line,
                format!("expected a number before {}, found {word:?}", names[0]),
            )
        })?;
        Ok((line, value))
    }

    /// The number before `name`, when a line gives it.
    pub fn optional(&self, names: &[&str]) -> Result<Option<(usize, f64)>, ImportError> {
        match self.find(names) {
            None => Ok(None),
            Some(_) => self.number(names).map(Some),
        }
    }

    /// The `count` numbers before `name` on a `v1 v2 …  name  description` line (BModes'
    /// tension-wire lines give one value per attachment), when a line gives them.
    pub fn numbers(
        &self,
        name: &str,
        count: usize,
    ) -> Result<Option<(usize, Vec<f64>)>, ImportError> {
        let found = self.lines.iter().enumerate().find(|(_, line)| {
            line.split_whitespace()
                .nth(count)
                .is_some_and(|w| w.trim_end_matches(':').eq_ignore_ascii_case(name))
        });
        let Some((i, line)) = found else {
            return Ok(None);
        };
        let values: Option<Vec<f64>> = line.split_whitespace().take(count).map(parse).collect();
        match values {
            Some(v) => Ok(Some((i + 1, v))),
            None => Err(self.error(
                i + 1,
                format!(
                    "expected {count} numbers before {name}, found {:?}",
                    line.trim()
                ),
            )),
        }
    }

    /// The line number (1-based) of the first line containing `marker`, case-insensitive.
    pub fn position(&self, marker: &str) -> Option<usize> {
        let marker = marker.to_ascii_lowercase();
        self.lines
            .iter()
            .position(|l| l.to_ascii_lowercase().contains(&marker))
            .map(|i| i + 1)
    }

    /// Line `n` (1-based), or an error saying what was expected there.
    pub fn line(&self, n: usize, expected: &str) -> Result<&'a str, ImportError> {
        self.lines
            .get(n.wrapping_sub(1))
            .copied()
            .ok_or_else(|| self.error(n, format!("the file ends here; expected {expected}")))
    }

    /// `count` rows of numbers from line `first`, each of at least `columns` numbers (the
    /// names, for the message).
    pub fn rows(
        &self,
        first: usize,
        count: usize,
        names: &[String],
    ) -> Result<Vec<Vec<f64>>, ImportError> {
        (0..count)
            .map(|k| {
                let n = first + k;
                let text = self.line(n, &format!("row {} of {count} of the table", k + 1))?;
                let values: Option<Vec<f64>> = text.split_whitespace().map(parse).collect();
                match values {
                    Some(v) if v.len() >= names.len() => Ok(v),
                    _ => Err(self.error(
                        n,
                        format!(
                            "expected row {} of {count}: {} numbers ({}), found {:?}",
                            k + 1,
                            names.len(),
                            names.join(" "),
                            text.trim()
                        ),
                    )),
                }
            })
            .collect()
    }
}

/// A number as Fortran and C write it (`1.5`, `1.5E+10`, `1.5d0`, `0.`), finite.
pub fn parse(word: &str) -> Option<f64> {
    let w = word.trim_end_matches(',').replace(['d', 'D'], "e");
    w.parse::<f64>().ok().filter(|v| v.is_finite())
}
