//! A small PNG encoder for 8-bit RGB images, so that PNG bytes can be produced in memory and
//! written atomically (plotters' own encoder only writes to a path, and the `png` crate is not a
//! direct dependency).
//!
//! Implements: the PNG container (W3C PNG Specification, 2nd ed., ISO/IEC 15948:2003: signature,
//! IHDR/IDAT/IEND chunks with CRC-32, colour type 2, bit depth 8, filter type 0 per scanline),
//! the zlib wrapper (RFC 1950: CMF/FLG header, Adler-32 trailer) and one fixed-Huffman deflate
//! block (RFC 1951 §3.2.5–3.2.6) fed by a greedy single-candidate LZ77 matcher. Plots are mostly
//! flat colour, for which this reaches a small fraction of the raw size.

/// PNG file signature (PNG spec §5.2).
pub(super) const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];

/// Encode an RGB image (`rgb` holds `width * height` pixels, 3 bytes each, row-major, top row
/// first) as PNG. Returns `None` when the buffer length does not match the dimensions.
pub(super) fn encode_rgb8(width: u32, height: u32, rgb: &[u8]) -> Option<Vec<u8>> {
    let row_bytes = (width as usize).checked_mul(3)?;
    if width == 0 || height == 0 || row_bytes.checked_mul(height as usize)? != rgb.len() {
        return None;
    }
    // Each scanline is prefixed by its filter type; 0 = None (PNG spec §9.2). The LZ77 stage
    // already captures repeats along a row (distance 3) and between rows (distance = stride).
    let mut raw = Vec::with_capacity(rgb.len() + height as usize);
    for row in rgb.chunks_exact(row_bytes) {
        raw.push(0);
        raw.extend_from_slice(row);
    }

    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&width.to_be_bytes());
    ihdr.extend_from_slice(&height.to_be_bytes());
    // bit depth 8, colour type 2 (truecolour), compression 0, filter 0, interlace 0 (spec §11.2.2)
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);

    let idat = zlib_compress(&raw);
    let mut out = Vec::with_capacity(idat.len() + 64);
    out.extend_from_slice(&SIGNATURE);
    push_chunk(&mut out, b"IHDR", &ihdr);
    push_chunk(&mut out, b"IDAT", &idat);
    push_chunk(&mut out, b"IEND", &[]);
    Some(out)
}

/// Chunk layout: length (big-endian), type, data, CRC-32 over type and data (PNG spec §5.3).
fn push_chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32_update(crc32_update(0xFFFF_FFFF, kind), data) ^ 0xFFFF_FFFF;
    out.extend_from_slice(&crc.to_be_bytes());
}

/// CRC-32 table for the reflected polynomial 0xEDB88320 (PNG spec Annex D).
const CRC_TABLE: [u32; 256] = {
    let mut table = [0u32; 256];
    let mut n = 0;
    while n < 256 {
        let mut c = n as u32;
        let mut k = 0;
        while k < 8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
            k += 1;
        }
        table[n] = c;
        n += 1;
    }
    table
};

fn crc32_update(mut crc: u32, bytes: &[u8]) -> u32 {
    for &b in bytes {
        crc = CRC_TABLE[((crc ^ b as u32) & 0xFF) as usize] ^ (crc >> 8);
    }
    crc
}

/// CRC-32 of `bytes` (PNG spec Annex D).
#[cfg(test)]
pub(super) fn crc32(bytes: &[u8]) -> u32 {
    crc32_update(0xFFFF_FFFF, bytes) ^ 0xFFFF_FFFF
}

/// Adler-32 checksum (RFC 1950 §8.2).
pub(super) fn adler32(bytes: &[u8]) -> u32 {
    const MOD_ADLER: u32 = 65_521;
    // 5552 is the largest run for which the sums cannot overflow u32 (RFC 1950 / zlib NMAX).
    const BLOCK: usize = 5552;
    let (mut a, mut b) = (1u32, 0u32);
    for block in bytes.chunks(BLOCK) {
        for &x in block {
            a += x as u32;
            b += a;
        }
        a %= MOD_ADLER;
        b %= MOD_ADLER;
    }
    (b << 16) | a
}

/// zlib stream: CMF 0x78 (deflate, 32 KiB window), FLG 0x01 (no dictionary, check bits making
/// CMF*256+FLG a multiple of 31), deflate data, Adler-32 big-endian (RFC 1950 §2.2).
fn zlib_compress(data: &[u8]) -> Vec<u8> {
    let mut w = BitWriter::with_capacity(data.len() / 8 + 64);
    w.out.extend_from_slice(&[0x78, 0x01]);
    deflate_fixed(data, &mut w);
    let mut out = w.finish();
    out.extend_from_slice(&adler32(data).to_be_bytes());
    out
}

/// Base lengths of length codes 257..=285 (RFC 1951 §3.2.5).
pub(super) const LEN_BASE: [u16; 29] = [
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131,
    163, 195, 227, 258,
];
pub(super) const LEN_EXTRA: [u8; 29] = [
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0,
];
/// Base distances of distance codes 0..=29 (RFC 1951 §3.2.5).
pub(super) const DIST_BASE: [u16; 30] = [
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537,
    2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577,
];
pub(super) const DIST_EXTRA: [u8; 30] = [
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13,
    13,
];

const MIN_MATCH: usize = 3;
const MAX_MATCH: usize = 258;
const WINDOW: usize = 32_768;
const HASH_BITS: u32 = 15;
const NO_POS: u32 = u32::MAX;

fn hash3(d: &[u8]) -> usize {
    let v = (d[0] as u32) | ((d[1] as u32) << 8) | ((d[2] as u32) << 16);
    (v.wrapping_mul(0x9E37_79B1) >> (32 - HASH_BITS)) as usize
}

/// One final fixed-Huffman block (BFINAL=1, BTYPE=01) covering all of `data`.
fn deflate_fixed(data: &[u8], w: &mut BitWriter) {
    w.put(1, 1);
    w.put(1, 2);
    let n = data.len();
    let mut head = vec![NO_POS; 1 << HASH_BITS];
    let mut i = 0;
    while i < n {
        if i + MIN_MATCH <= n {
            let h = hash3(&data[i..]);
            let candidate = head[h];
            head[h] = i as u32;
            if candidate != NO_POS && i - candidate as usize <= WINDOW {
                let c = candidate as usize;
                let limit = MAX_MATCH.min(n - i);
                let len = (0..limit)
                    .take_while(|&k| data[c + k] == data[i + k])
                    .count();
                if len >= MIN_MATCH {
                    put_match(w, len, i - c);
                    let end = (i + len).min(n - MIN_MATCH + 1);
                    for j in i + 1..end {
                        head[hash3(&data[j..])] = j as u32;
                    }
                    i += len;
                    continue;
                }
            }
        }
        put_literal_or_length_symbol(w, data[i] as u16);
        i += 1;
    }
    put_literal_or_length_symbol(w, 256); // end of block
}

/// Fixed literal/length code (RFC 1951 §3.2.6): 0–143 → 8 bits from 0x30, 144–255 → 9 bits from
/// 0x190, 256–279 → 7 bits from 0, 280–287 → 8 bits from 0xC0.
fn put_literal_or_length_symbol(w: &mut BitWriter, sym: u16) {
    let sym = sym as u32;
    let (code, len) = match sym {
        0..=143 => (0x30 + sym, 8),
        144..=255 => (0x190 + sym - 144, 9),
        256..=279 => (sym - 256, 7),
        _ => (0xC0 + sym - 280, 8),
    };
    w.put_huffman(code, len);
}

fn put_match(w: &mut BitWriter, len: usize, dist: usize) {
    let li = LEN_BASE.partition_point(|&b| b as usize <= len) - 1;
    put_literal_or_length_symbol(w, 257 + li as u16);
    w.put((len - LEN_BASE[li] as usize) as u32, LEN_EXTRA[li] as u32);
    let di = DIST_BASE.partition_point(|&b| b as usize <= dist) - 1;
    w.put_huffman(di as u32, 5); // fixed distance codes are 5-bit values 0..=29
    w.put(
        (dist - DIST_BASE[di] as usize) as u32,
        DIST_EXTRA[di] as u32,
    );
}

/// Packs bits least-significant first (RFC 1951 §3.1.1).
struct BitWriter {
    out: Vec<u8>,
    acc: u64,
    nbits: u32,
}

impl BitWriter {
    fn with_capacity(cap: usize) -> Self {
        Self {
            out: Vec::with_capacity(cap),
            acc: 0,
            nbits: 0,
        }
    }

    /// Write the low `n` bits of `bits`, least significant first (n ≤ 32).
    fn put(&mut self, bits: u32, n: u32) {
        self.acc |= (bits as u64) << self.nbits;
        self.nbits += n;
        while self.nbits >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.nbits -= 8;
        }
    }

    /// Huffman codes are defined most significant bit first, so they are bit-reversed.
    fn put_huffman(&mut self, code: u32, len: u32) {
        self.put(code.reverse_bits() >> (32 - len), len);
    }

    fn finish(mut self) -> Vec<u8> {
        if self.nbits > 0 {
            self.out.push(self.acc as u8);
        }
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::super::png_decode::{decode_png, inflate};
    use super::*;

    /// Streams produced by zlib 1.x (raw deflate, `Z_FIXED` strategy for the first, level 0 for
    /// the second) — independent known answers for the test decoder.
    const ZLIB_FIXED: [u8; 20] = [
        43, 200, 73, 204, 203, 204, 75, 87, 40, 64, 163, 51, 74, 115, 114, 116, 144, 72, 69, 0,
    ];
    const ZLIB_STORED: [u8; 11] = [1, 6, 0, 249, 255, 115, 116, 111, 114, 101, 100];

    /// Deterministic pseudo-random bytes (64-bit LCG, Knuth MMIX constants).
    fn noise(n: usize, seed: u64) -> Vec<u8> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (s >> 56) as u8
            })
            .collect()
    }

    #[test]
    fn checksums_match_published_check_values() {
        // CRC-32 check value for "123456789" (PNG spec Annex D / the CRC catalogue).
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        // Adler-32 of "Wikipedia", the textbook example.
        assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
    }

    #[test]
    fn test_decoder_reads_streams_from_zlib() {
        let text = inflate(&ZLIB_FIXED).unwrap();
        assert_eq!(text, b"planing planing planing hull, hull, hull!");
        assert_eq!(inflate(&ZLIB_STORED).unwrap(), b"stored");
    }

    #[test]
    fn deflate_round_trips_runs_noise_and_far_repeats() {
        let mut data = vec![7u8; 1000]; // runs longer than MAX_MATCH
        data.extend(noise(WINDOW, 1)); // incompressible
        let repeat = data[1000..1600].to_vec();
        data.extend(repeat); // a repeat exactly WINDOW bytes back: the largest legal distance
        data.extend(noise(1000, 2));
        data.extend(b"ab"); // tail shorter than MIN_MATCH
        let z = zlib_compress(&data);
        assert_eq!(&z[..2], &[0x78, 0x01]);
        assert_eq!(inflate(&z[2..z.len() - 4]).unwrap(), data);
        assert_eq!(
            inflate(&zlib_compress(&[])[2..6]).unwrap(),
            Vec::<u8>::new()
        );
    }

    #[test]
    fn extreme_lengths_and_distances_encode_correctly() {
        let literals = noise(WINDOW, 3);
        let mut w = BitWriter::with_capacity(WINDOW * 2);
        w.put(1, 1);
        w.put(1, 2);
        for &b in &literals {
            put_literal_or_length_symbol(&mut w, b as u16);
        }
        put_match(&mut w, MAX_MATCH, WINDOW); // longest match at the largest distance
        put_match(&mut w, MIN_MATCH, 1);
        put_literal_or_length_symbol(&mut w, 256);
        let mut expected = literals.clone();
        expected.extend_from_slice(&literals[..MAX_MATCH]);
        let last = *expected.last().unwrap();
        expected.extend([last; MIN_MATCH]);
        assert_eq!(inflate(&w.finish()).unwrap(), expected);
    }

    #[test]
    fn png_round_trips_pixels_and_size() {
        let (w, h) = (37, 23);
        let rgb = noise(3 * w * h, 42);
        let png = encode_rgb8(w as u32, h as u32, &rgb).unwrap();
        assert_eq!(&png[..8], &SIGNATURE);
        let img = decode_png(&png).unwrap();
        assert_eq!((img.width, img.height), (w as u32, h as u32));
        assert_eq!(img.rgb, rgb);
    }

    #[test]
    fn flat_image_compresses_well() {
        // A blank 800x500 plot background: 1.2 MB raw. Fixed-Huffman matches of 258 bytes
        // cost ~12 bits each, so the stream must be far below 1/50 of the raw size.
        const MAX_FRACTION: f64 = 1.0 / 50.0;
        let rgb = vec![255u8; 800 * 500 * 3];
        let png = encode_rgb8(800, 500, &rgb).unwrap();
        assert!(
            (png.len() as f64) < MAX_FRACTION * rgb.len() as f64,
            "{}",
            png.len()
        );
        assert_eq!(decode_png(&png).unwrap().rgb, rgb);
    }

    #[test]
    fn rejects_mismatched_buffer() {
        assert!(encode_rgb8(10, 10, &[0; 299]).is_none());
        assert!(encode_rgb8(0, 10, &[]).is_none());
    }
}
