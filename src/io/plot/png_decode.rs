//! Test-only decoder for what `png::encode_rgb8` writes (stored and fixed-Huffman deflate
//! blocks, filter type 0), written from RFC 1950/1951 and the PNG specification independently
//! of the encoder's code tables: canonical Huffman codes are rebuilt from code lengths
//! (RFC 1951 §3.2.2). Lets tests check PNG output end to end without a PNG dependency.

use super::png::{DIST_BASE, DIST_EXTRA, LEN_BASE, LEN_EXTRA, SIGNATURE, adler32, crc32};

/// A decoded RGB8 image.
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
}

struct Bits<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Bits<'_> {
    fn bit(&mut self) -> Result<u32, String> {
        let byte = *self
            .data
            .get(self.pos / 8)
            .ok_or("deflate stream ends early")?;
        let b = (byte >> (self.pos % 8)) & 1;
        self.pos += 1;
        Ok(b as u32)
    }
    fn bits(&mut self, n: u32) -> Result<u32, String> {
        let mut v = 0;
        for k in 0..n {
            v |= self.bit()? << k;
        }
        Ok(v)
    }
}

/// Canonical Huffman table from code lengths (RFC 1951 §3.2.2).
struct Huffman {
    counts: [u16; 16],
    symbols: Vec<u16>,
}

impl Huffman {
    fn from_lengths(lengths: &[u8]) -> Self {
        let mut counts = [0u16; 16];
        for &l in lengths {
            counts[l as usize] += 1;
        }
        counts[0] = 0;
        let mut offsets = [0u16; 16];
        for l in 1..16 {
            offsets[l] = offsets[l - 1] + counts[l - 1];
        }
        let mut symbols = vec![0; lengths.len()];
        for (sym, &l) in lengths.iter().enumerate() {
            if l != 0 {
                symbols[offsets[l as usize] as usize] = sym as u16;
                offsets[l as usize] += 1;
            }
        }
        Self { counts, symbols }
    }

    fn decode(&self, bits: &mut Bits) -> Result<u16, String> {
        let (mut code, mut first, mut index) = (0i32, 0i32, 0i32);
        for len in 1..16 {
            code |= bits.bit()? as i32;
            let count = self.counts[len] as i32;
            if code - first < count {
                return Ok(self.symbols[(index + code - first) as usize]);
            }
            index += count;
            first = (first + count) << 1;
            code <<= 1;
        }
        Err("invalid Huffman code".into())
    }
}

/// Raw deflate with stored and fixed-Huffman blocks (RFC 1951 §3.2.3–3.2.6).
pub fn inflate(data: &[u8]) -> Result<Vec<u8>, String> {
    let mut lit_lengths = [0u8; 288];
    lit_lengths[..144].fill(8);
    lit_lengths[144..256].fill(9);
    lit_lengths[256..280].fill(7);
    lit_lengths[280..].fill(8);
    let lit = Huffman::from_lengths(&lit_lengths);
    let dist = Huffman::from_lengths(&[5u8; 30]);

    let mut bits = Bits { data, pos: 0 };
    let mut out: Vec<u8> = Vec::new();
    loop {
        let last = bits.bit()?;
        match bits.bits(2)? {
            0 => {
                bits.pos = bits.pos.div_ceil(8) * 8;
                let len = bits.bits(16)?;
                let nlen = bits.bits(16)?;
                if len != !nlen & 0xFFFF {
                    return Err("stored block length check failed".into());
                }
                let start = bits.pos / 8;
                let block = data
                    .get(start..start + len as usize)
                    .ok_or("stored block ends early")?;
                out.extend_from_slice(block);
                bits.pos += 8 * len as usize;
            }
            1 => loop {
                let sym = lit.decode(&mut bits)? as usize;
                if sym < 256 {
                    out.push(sym as u8);
                } else if sym == 256 {
                    break;
                } else {
                    let li = sym - 257;
                    let len = LEN_BASE[li] as usize + bits.bits(LEN_EXTRA[li] as u32)? as usize;
                    let di = dist.decode(&mut bits)? as usize;
                    let d = DIST_BASE[di] as usize + bits.bits(DIST_EXTRA[di] as u32)? as usize;
                    if d > out.len() {
                        return Err("distance beyond output".into());
                    }
                    for _ in 0..len {
                        out.push(out[out.len() - d]);
                    }
                }
            },
            other => return Err(format!("unsupported block type {other}")),
        }
        if last == 1 {
            return Ok(out);
        }
    }
}

/// Decode a PNG written by `png::encode_rgb8`, checking every chunk CRC and the Adler-32.
pub fn decode_png(bytes: &[u8]) -> Result<Image, String> {
    if bytes.get(..8) != Some(&SIGNATURE[..]) {
        return Err("missing PNG signature".into());
    }
    let (mut pos, mut ihdr, mut idat) = (8, None, Vec::new());
    loop {
        let header = bytes.get(pos..pos + 8).ok_or("truncated chunk header")?;
        let len = u32::from_be_bytes(header[..4].try_into().unwrap()) as usize;
        let kind_and_data = bytes.get(pos + 4..pos + 8 + len).ok_or("truncated chunk")?;
        let crc = bytes
            .get(pos + 8 + len..pos + 12 + len)
            .ok_or("missing CRC")?;
        if crc32(kind_and_data) != u32::from_be_bytes(crc.try_into().unwrap()) {
            return Err("chunk CRC mismatch".into());
        }
        let data = &kind_and_data[4..];
        match &kind_and_data[..4] {
            b"IHDR" => ihdr = Some(data.to_vec()),
            b"IDAT" => idat.extend_from_slice(data),
            b"IEND" => break,
            _ => {}
        }
        pos += 12 + len;
    }
    let ihdr = ihdr.ok_or("no IHDR")?;
    let width = u32::from_be_bytes(ihdr[0..4].try_into().unwrap());
    let height = u32::from_be_bytes(ihdr[4..8].try_into().unwrap());
    if ihdr[8..13] != [8, 2, 0, 0, 0] {
        return Err("not 8-bit RGB, non-interlaced".into());
    }
    if idat.len() < 6 || !(idat[0] as u32 * 256 + idat[1] as u32).is_multiple_of(31) {
        return Err("bad zlib header".into());
    }
    let raw = inflate(&idat[2..idat.len() - 4])?;
    let adler = u32::from_be_bytes(idat[idat.len() - 4..].try_into().unwrap());
    if adler32(&raw) != adler {
        return Err("Adler-32 mismatch".into());
    }
    let stride = 1 + 3 * width as usize;
    if raw.len() != stride * height as usize {
        return Err(format!("raw size {} for {width}x{height}", raw.len()));
    }
    let mut rgb = Vec::with_capacity(3 * (width * height) as usize);
    for line in raw.chunks_exact(stride) {
        if line[0] != 0 {
            return Err(format!("unexpected filter type {}", line[0]));
        }
        rgb.extend_from_slice(&line[1..]);
    }
    Ok(Image { width, height, rgb })
}
