//! Line and token scanning shared by the text readers.

use crate::error::{Error, Result};

/// Lines of a byte buffer with their 1-based numbers; `\r\n` and `\n` both end a line, and
/// everything from `#` on is a comment.
pub struct Lines<'a> {
    rest: &'a [u8],
    number: usize,
    comments: bool,
}

impl<'a> Lines<'a> {
    /// Lines of `bytes`, numbered from 1.
    pub fn new(bytes: &'a [u8]) -> Self {
        Lines {
            rest: bytes,
            number: 0,
            comments: true,
        }
    }

    /// Lines of `bytes` for formats where `#` is an ordinary character.
    pub fn raw(bytes: &'a [u8]) -> Self {
        Lines {
            rest: bytes,
            number: 0,
            comments: false,
        }
    }

    /// The same lines numbered on from `number` (the first is `number + 1`), for a buffer
    /// that continues one whose last line was `number`.
    pub fn numbered_after(mut self, number: usize) -> Self {
        self.number = number;
        self
    }

    /// The byte offset of `rest()` within the buffer the lines started from.
    pub fn consumed(&self, start: &[u8]) -> usize {
        start.len() - self.rest.len()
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
        // One scan finds the end of the line or the start of a comment, whichever is first.
        let stop = if self.comments {
            find_either(self.rest, b'\n', b'#')
        } else {
            find_either(self.rest, b'\n', b'\n')
        };
        let (mut line, end) = match stop {
            Some(i) if self.rest[i] == b'#' => {
                let nl =
                    find_either(&self.rest[i..], b'\n', b'\n').map_or(self.rest.len(), |j| i + j);
                (&self.rest[..i], nl)
            }
            Some(i) => (&self.rest[..i], i),
            None => (self.rest, self.rest.len()),
        };
        self.rest = if end < self.rest.len() {
            &self.rest[end + 1..]
        } else {
            &[]
        };
        self.number += 1;
        if let Some(b'\r') = line.last() {
            line = &line[..line.len() - 1];
        }
        Some((self.number, line))
    }
}

/// The size of the pieces line readers take a file in: a few megabytes.
pub const LINE_CHUNK: usize = 4 << 20;

/// Calls `f` on the file at `path` in pieces of about `piece` bytes (see [`LINE_CHUNK`]),
/// each ending at the end of a line (the last may end without one) that does not end in `\\`
/// (a continued line stays in one piece), so that a reader of lines never holds the whole
/// file. Errors: `Io` naming the path, or what `f` returns.
pub fn for_each_line_chunk(
    path: &std::path::Path,
    piece: usize,
    mut f: impl FnMut(&[u8]) -> Result<()>,
) -> Result<()> {
    use std::io::Read;
    let io = |e| super::read_error(path, e);
    let mut file = std::fs::File::open(path).map_err(io)?;
    let mut buf: Vec<u8> = Vec::with_capacity(piece);
    loop {
        // Another piece after what is kept over (which grows for a line longer than one);
        // `read_to_end` on `take` stops at the piece or the end of the file.
        let n = (&mut file)
            .take(piece as u64)
            .read_to_end(&mut buf)
            .map_err(io)?;
        let eof = n < piece;
        let end = if eof {
            buf.len()
        } else {
            line_chunk_end(&buf).unwrap_or(0)
        };
        if end > 0 {
            f(&buf[..end])?;
            buf.drain(..end);
        }
        if eof {
            return Ok(());
        }
    }
}

/// The length of the longest prefix of `buf` that ends with a newline whose line, read as
/// [`Lines`] reads it (comment cut, `\r` dropped), does not end in `\\`.
fn line_chunk_end(buf: &[u8]) -> Option<usize> {
    let mut end = buf.len();
    while let Some(nl) = buf[..end].iter().rposition(|&b| b == b'\n') {
        let from = buf[..nl]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        let mut line = &buf[from..nl];
        if let Some(c) = line.iter().position(|&b| b == b'#') {
            line = &line[..c];
        }
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        if line.last() != Some(&b'\\') {
            return Some(nl + 1);
        }
        end = nl;
    }
    None
}

/// The first position of byte `a` or byte `b`, eight bytes at a time (the bit trick finds a
/// zero byte in a word: Hacker's Delight 6-1).
fn find_either(s: &[u8], a: u8, b: u8) -> Option<usize> {
    const LO: u64 = 0x0101_0101_0101_0101;
    const HI: u64 = 0x8080_8080_8080_8080;
    let (wa, wb) = (LO * a as u64, LO * b as u64);
    let zero = |x: u64| x.wrapping_sub(LO) & !x & HI;
    let mut i = 0;
    while i + 8 <= s.len() {
        let w = u64::from_le_bytes(s[i..i + 8].try_into().unwrap());
        if zero(w ^ wa) | zero(w ^ wb) != 0 {
            break;
        }
        i += 8;
    }
    s[i..].iter().position(|&c| c == a || c == b).map(|k| i + k)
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
    // ASCII (what numbers are) is valid UTF-8; the check is cheaper than a full validation.
    let text = if token.is_ascii() {
        // SAFETY: every ASCII byte sequence is valid UTF-8.
        Some(unsafe { std::str::from_utf8_unchecked(token) })
    } else {
        std::str::from_utf8(token).ok()
    };
    let v: f64 = text.and_then(|s| s.parse().ok()).ok_or_else(|| {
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
    // Fast path for the common case: an optional sign and up to 18 digits, which cannot
    // overflow, in one pass. Anything else goes through the standard parser for its verdict.
    let (neg, digits) = match token.first() {
        Some(b'-') => (true, &token[1..]),
        Some(b'+') => (false, &token[1..]),
        _ => (false, token),
    };
    if !digits.is_empty() && digits.len() <= 18 {
        let mut v = 0i64;
        let mut ok = true;
        for &d in digits {
            let k = d.wrapping_sub(b'0');
            ok &= k < 10;
            v = v.wrapping_mul(10).wrapping_add(k as i64);
        }
        if ok {
            return Ok(if neg { -v } else { v });
        }
    }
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

/// Whitespace-separated tokens of a buffer, streamed, with the line each is on; `#` is an
/// ordinary character.
pub struct Stream<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Stream<'a> {
    /// Tokens of `bytes`, whose first byte is on line `line`.
    pub fn new(bytes: &'a [u8], line: usize) -> Self {
        Stream {
            bytes,
            pos: 0,
            line,
        }
    }

    /// Tokens of `bytes` from byte `pos`, which is on line `line`.
    pub fn new_at(bytes: &'a [u8], pos: usize, line: usize) -> Self {
        Stream {
            bytes,
            pos: pos.min(bytes.len()),
            line,
        }
    }

    /// The line the stream is on, without moving.
    pub fn line_here(&self) -> usize {
        self.line
    }

    /// The line of the next token (or of the end).
    pub fn line(&mut self) -> usize {
        self.skip_space();
        self.line
    }

    /// The byte offset of the next unread byte.
    pub fn pos(&self) -> usize {
        self.pos
    }

    fn skip_space(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if !b.is_ascii_whitespace() {
                break;
            }
            if b == b'\n' {
                self.line += 1;
            }
            self.pos += 1;
        }
    }

    /// The next token and its line, or `None` at the end.
    pub fn next_token(&mut self) -> Option<(usize, &'a [u8])> {
        self.skip_space();
        let start = self.pos;
        while self
            .bytes
            .get(self.pos)
            .is_some_and(|b| !b.is_ascii_whitespace())
        {
            self.pos += 1;
        }
        (self.pos > start).then(|| (self.line, &self.bytes[start..self.pos]))
    }

    /// The next token, or a parse error saying the file ends where `what` was expected.
    pub fn token(&mut self, what: &str) -> Result<(usize, &'a [u8])> {
        let line = self.line();
        self.next_token()
            .ok_or_else(|| Error::parse(format!("line {line}: the file ends before {what}")))
    }

    /// The next token as a finite f64.
    pub fn f64(&mut self, what: &str) -> Result<f64> {
        let (l, t) = self.token(what)?;
        parse_f64(t, l, what)
    }

    /// The next token as an integer.
    pub fn i64(&mut self, what: &str) -> Result<i64> {
        let (l, t) = self.token(what)?;
        parse_i64(t, l, what)
    }

    /// The next token as a count (0 ..= i32::MAX).
    pub fn count(&mut self, what: &str) -> Result<usize> {
        let (l, t) = self.token(what)?;
        parse_count(t, l, what)
    }

    /// The rest of the current line, consumed (for headers that carry free text).
    pub fn rest_of_line(&mut self) -> &'a [u8] {
        let start = self.pos;
        while self.bytes.get(self.pos).is_some_and(|&b| b != b'\n') {
            self.pos += 1;
        }
        let s = &self.bytes[start..self.pos];
        if self.pos < self.bytes.len() {
            self.pos += 1;
            self.line += 1;
        }
        s
    }

    /// Bytes left, at most (a bound on the tokens still to come, for checking header counts).
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    /// Fails, naming `line`, when `n` tokens of `what` (which a header claims) cannot be in the
    /// rest of the text: checked before anything is sized by the claim.
    pub fn check_room(&self, n: usize, line: usize, what: &str) -> Result<()> {
        if n > self.remaining() {
            return Err(Error::parse(format!(
                "line {line}: {n} {what} cannot fit in the rest of the file"
            )));
        }
        Ok(())
    }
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
        // The fast path hands anything but digits to the standard parser.
        assert_eq!(
            parse_i64(b"-123456789012345678", 1, "n").unwrap(),
            -123456789012345678
        );
        assert!(parse_i64(b"99999999999999999x", 1, "n").is_err());
        assert!(
            parse_i64(
                b"\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff",
                1,
                "n"
            )
            .is_err()
        );
        assert_eq!(parse_i64(b"+7", 1, "n").unwrap(), 7);
        assert!(parse_f64(b"1\xe9", 1, "x").is_err());
    }
}
