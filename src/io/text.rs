//! Line and token scanning shared by the text readers.

use crate::error::{Error, Result};

/// Lines of a byte buffer with their 1-based numbers; `\r\n` and `\n` both end a line, and
/// everything from `#` on is a comment.
pub struct Lines<'a> {
    rest: &'a [u8],
    number: usize,
}

impl<'a> Lines<'a> {
    /// Lines of `bytes`, numbered from 1.
    pub fn new(bytes: &'a [u8]) -> Self {
        Lines {
            rest: bytes,
            number: 0,
        }
    }

    /// The number of the last line returned (0 before the first).
    pub fn number(&self) -> usize {
        self.number
    }

    /// What follows the last line returned, unread.
    pub fn rest(&self) -> &'a [u8] {
        self.rest
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, &'a [u8]);

    fn next(&mut self) -> Option<Self::Item> {
        if self.rest.is_empty() {
            return None;
        }
        let end = self
            .rest
            .iter()
            .position(|&b| b == b'\n')
            .unwrap_or(self.rest.len());
        let mut line = &self.rest[..end];
        self.rest = if end < self.rest.len() {
            &self.rest[end + 1..]
        } else {
            &[]
        };
        self.number += 1;
        if let Some(hash) = line.iter().position(|&b| b == b'#') {
            line = &line[..hash];
        }
        if let Some(b'\r') = line.last() {
            line = &line[..line.len() - 1];
        }
        Some((self.number, line))
    }
}

/// Whitespace-separated tokens of a line.
pub fn tokens(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|b| b.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
}

/// True when the line holds nothing but white space.
pub fn is_blank(line: &[u8]) -> bool {
    line.iter().all(|b| b.is_ascii_whitespace())
}

/// A token shown in an error message, shortened and made printable.
pub fn show(token: &[u8]) -> String {
    let s = String::from_utf8_lossy(&token[..token.len().min(40)]).into_owned();
    if token.len() > 40 {
        format!("{s}...")
    } else {
        s
    }
}

/// A finite f64, or a parse error naming the line and the token.
pub fn parse_f64(token: &[u8], line: usize, what: &str) -> Result<f64> {
    let v: f64 = std::str::from_utf8(token)
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| {
            Error::parse(format!(
                "line {line}: {what} '{}' is not a number",
                show(token)
            ))
        })?;
    if !v.is_finite() {
        return Err(Error::parse(format!(
            "line {line}: {what} '{}' is not finite",
            show(token)
        )));
    }
    Ok(v)
}

/// A signed integer, or a parse error naming the line and the token.
pub fn parse_i64(token: &[u8], line: usize, what: &str) -> Result<i64> {
    std::str::from_utf8(token)
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| {
            Error::parse(format!(
                "line {line}: {what} '{}' is not an integer",
                show(token)
            ))
        })
}

/// A count (non-negative, at most `i32::MAX`), or a parse error.
pub fn parse_count(token: &[u8], line: usize, what: &str) -> Result<usize> {
    let v = parse_i64(token, line, what)?;
    if v < 0 || v > i32::MAX as i64 {
        return Err(Error::parse(format!(
            "line {line}: {what} {v} is out of range"
        )));
    }
    Ok(v as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_lines_and_strips_comments_and_cr() {
        let l: Vec<(usize, &[u8])> = Lines::new(b"a b\r\n# c\nd # e\n\nf").collect();
        assert_eq!(
            l,
            vec![(1, &b"a b"[..]), (2, b""), (3, b"d "), (4, b""), (5, b"f")]
        );
    }

    #[test]
    fn rejects_bad_numbers_with_the_line() {
        assert_eq!(parse_f64(b"1e3", 1, "x").unwrap(), 1000.0);
        let e = parse_f64(b"nan", 7, "x").unwrap_err();
        assert!(e.message().starts_with("line 7:"), "{e}");
        assert!(parse_f64(b"1.2.3", 1, "x").is_err());
        assert!(parse_count(b"-1", 1, "n").is_err());
    }
}
