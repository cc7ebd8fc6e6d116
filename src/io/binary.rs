//! Reading binary records with their byte offsets, for the binary readers' messages.

use crate::error::{Error, Result};

/// A numeric type as binary formats name them (PLY's `char`…`double`, VTK's `int`, `float`…).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scalar {
    /// Signed 8-bit.
    I8,
    /// Unsigned 8-bit.
    U8,
    /// Signed 16-bit.
    I16,
    /// Unsigned 16-bit.
    U16,
    /// Signed 32-bit.
    I32,
    /// Unsigned 32-bit.
    U32,
    /// Signed 64-bit.
    I64,
    /// Unsigned 64-bit.
    U64,
    /// IEEE single.
    F32,
    /// IEEE double.
    F64,
}

impl Scalar {
    /// The type a PLY or VTK type name means, either spelling (`int` / `int32`, `float` /
    /// `float32`, `vtktypeint64` …).
    pub fn from_name(name: &[u8]) -> Option<Scalar> {
        Some(match name.to_ascii_lowercase().as_slice() {
            b"char" | b"int8" | b"vtktypeint8" | b"signed_char" => Scalar::I8,
            b"uchar" | b"uint8" | b"unsigned_char" | b"vtktypeuint8" | b"bit" => Scalar::U8,
            b"short" | b"int16" | b"vtktypeint16" => Scalar::I16,
            b"ushort" | b"uint16" | b"unsigned_short" | b"vtktypeuint16" => Scalar::U16,
            b"int" | b"int32" | b"vtktypeint32" => Scalar::I32,
            b"uint" | b"uint32" | b"unsigned_int" | b"vtktypeuint32" | b"vtkidtype" => Scalar::U32,
            b"long" | b"int64" | b"vtktypeint64" | b"vtkidtype64" => Scalar::I64,
            b"ulong" | b"uint64" | b"unsigned_long" | b"vtktypeuint64" => Scalar::U64,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    /// Bytes per value.
    pub fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::I64 | Scalar::U64 | Scalar::F64 => 8,
        }
    }

    /// True for the two floating-point types.
    pub fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }
}

/// A cursor over binary data that names the byte offset when it runs out.
pub struct Reader<'a> {
    data: &'a [u8],
    at: usize,
    /// Where `data` starts in the file, so offsets in messages are file offsets.
    base: usize,
    big_endian: bool,
}

impl<'a> Reader<'a> {
    /// A reader of `data`, which starts at byte `base` of the file.
    pub fn new(data: &'a [u8], base: usize, big_endian: bool) -> Self {
        Reader {
            data,
            at: 0,
            base,
            big_endian,
        }
    }

    /// The file offset of the next byte.
    pub fn offset(&self) -> usize {
        self.base + self.at
    }

    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.data.len() - self.at
    }

    /// The unread rest.
    pub fn rest(&self) -> &'a [u8] {
        &self.data[self.at..]
    }

    /// The next `n` bytes, or a parse error saying what was being read.
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        if n > self.remaining() {
            return Err(Error::parse(format!(
                "byte {}: the file ends in {what} ({n} bytes needed, {} left)",
                self.offset(),
                self.remaining()
            )));
        }
        let s = &self.data[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N]> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        if self.big_endian {
            a.reverse();
        }
        Ok(a)
    }

    /// One value of type `t`, as f64 (integers above 2^53 lose precision; callers range-check).
    pub fn value(&mut self, t: Scalar, what: &str) -> Result<f64> {
        Ok(match t {
            Scalar::I8 => self.array::<1>(what)?[0] as i8 as f64,
            Scalar::U8 => self.array::<1>(what)?[0] as f64,
            Scalar::I16 => i16::from_le_bytes(self.array(what)?) as f64,
            Scalar::U16 => u16::from_le_bytes(self.array(what)?) as f64,
            Scalar::I32 => i32::from_le_bytes(self.array(what)?) as f64,
            Scalar::U32 => u32::from_le_bytes(self.array(what)?) as f64,
            Scalar::I64 => i64::from_le_bytes(self.array(what)?) as f64,
            Scalar::U64 => u64::from_le_bytes(self.array(what)?) as f64,
            Scalar::F32 => f32::from_le_bytes(self.array(what)?) as f64,
            Scalar::F64 => f64::from_le_bytes(self.array(what)?),
        })
    }

    /// One integer of type `t` (a float type must hold an integral value).
    pub fn integer(&mut self, t: Scalar, what: &str) -> Result<i64> {
        let at = self.offset();
        Ok(match t {
            Scalar::I64 => i64::from_le_bytes(self.array(what)?),
            Scalar::U64 => {
                let v = u64::from_le_bytes(self.array(what)?);
                i64::try_from(v)
                    .map_err(|_| Error::parse(format!("byte {at}: {what} {v} is out of range")))?
            }
            _ => {
                let v = self.value(t, what)?;
                if v.fract() != 0.0 || !v.is_finite() || v.abs() > 9.0e15 {
                    return Err(Error::parse(format!(
                        "byte {at}: {what} {v} is not an integer"
                    )));
                }
                v as i64
            }
        })
    }

    /// A finite coordinate of type `t`.
    pub fn coordinate(&mut self, t: Scalar, what: &str) -> Result<f64> {
        let at = self.offset();
        let v = self.value(t, what)?;
        if !v.is_finite() {
            return Err(Error::parse(format!("byte {at}: {what} is not finite")));
        }
        Ok(v)
    }

    /// A little- or big-endian (as the reader is) i32.
    pub fn i32(&mut self, what: &str) -> Result<i32> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }

    /// A little- or big-endian u32.
    pub fn u32(&mut self, what: &str) -> Result<u32> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }

    /// A little- or big-endian f32.
    pub fn f32(&mut self, what: &str) -> Result<f32> {
        Ok(f32::from_le_bytes(self.array(what)?))
    }

    /// A little- or big-endian f64.
    pub fn f64(&mut self, what: &str) -> Result<f64> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }

    /// Skips `n` bytes.
    pub fn skip(&mut self, n: usize, what: &str) -> Result<()> {
        self.take(n, what).map(|_| ())
    }
}

/// `count · size` bytes must fit in what is left: checked before any allocation sized by a
/// header's count.
pub fn check_room(count: usize, size: usize, r: &Reader, what: &str) -> Result<()> {
    let need = count.saturating_mul(size);
    if need > r.remaining() {
        return Err(Error::parse(format!(
            "byte {}: {count} {what} need {need} bytes but {} are left",
            r.offset(),
            r.remaining()
        )));
    }
    Ok(())
}

/// Standard base64 (RFC 4648, with padding), for VTK XML's binary arrays.
pub fn base64_encode(data: &[u8], out: &mut Vec<u8>) {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for c in data.chunks(3) {
        let b = [c[0], *c.get(1).unwrap_or(&0), *c.get(2).unwrap_or(&0)];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        out.push(A[(n >> 18) as usize & 63]);
        out.push(A[(n >> 12) as usize & 63]);
        out.push(if c.len() > 1 {
            A[(n >> 6) as usize & 63]
        } else {
            b'='
        });
        out.push(if c.len() > 2 {
            A[n as usize & 63]
        } else {
            b'='
        });
    }
}

/// Decodes base64, ignoring white space; `None` on any other bad character or a bad length.
pub fn base64_decode(text: &[u8]) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let mut acc = 0u32;
    let mut bits = 0;
    let mut pad = 0;
    for &c in text {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' => {
                pad += 1;
                continue;
            }
            c if c.is_ascii_whitespace() => continue,
            _ => return None,
        };
        if pad > 0 {
            return None;
        }
        acc = acc << 6 | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
        }
    }
    if pad > 2 || bits >= 6 {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips() {
        for n in 0..20 {
            let data: Vec<u8> = (0..n).map(|i| (i * 37 + 11) as u8).collect();
            let mut e = Vec::new();
            base64_encode(&data, &mut e);
            assert_eq!(base64_decode(&e).unwrap(), data);
        }
        let mut e = Vec::new();
        base64_encode(b"Man", &mut e);
        assert_eq!(e, b"TWFu");
        assert!(base64_decode(b"TW=u").is_none());
    }

    #[test]
    fn reader_names_the_offset() {
        let mut r = Reader::new(&[1, 0, 0, 0, 2], 10, false);
        assert_eq!(r.i32("count").unwrap(), 1);
        let e = r.i32("count").unwrap_err();
        assert!(e.message().starts_with("byte 14:"), "{e}");
        let mut r = Reader::new(&[0, 0, 0, 7], 0, true);
        assert_eq!(r.integer(Scalar::U32, "n").unwrap(), 7);
    }
}
