//! The files of a Sphinx-3 semi-continuous / phonetically-tied-mixture (PTM) acoustic model, as
//! CMU Sphinx's trainer writes them and pocketsphinx reads them:
//!
//! - `mdef` (binary, `BMDF`): the CI phones, every triphone `(base, left, right, word position)`
//!   with its senone sequence and transition matrix;
//! - `means`, `variances` (Sphinx-3 binary with a text header up to `endhdr`): one codebook of
//!   Gaussians per CI phone and feature stream;
//! - `sendump`: the mixture weights of every senone over its codebook, as 8-bit negated logs
//!   (base 1.0001, shifted right by 10 bits);
//! - `transition_matrices`: one matrix per CI phone, `n_state - 1` emitting rows by `n_state`
//!   columns, the last column the exit.
//!
//! All integers are little-endian in the files read here (the byte-order marker is checked).

use crate::error::{Result, SphinxError};

/// Emitting states of every phone HMM.
pub const N_EMIT: usize = 3;

/// Word position of a triphone (Sphinx's order: internal, begin, end, single).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WordPos {
    Internal = 0,
    Begin = 1,
    End = 2,
    Single = 3,
}

/// The sort key of a triphone.
pub fn triphone_key(base: u8, left: u8, right: u8, pos: WordPos) -> u32 {
    u32::from_be_bytes([base, left, right, pos as u8])
}

/// A little-endian reader over a file's bytes.
struct Reader<'a> {
    file: &'static str,
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn new(file: &'static str, bytes: &'a [u8]) -> Self {
        Reader {
            file,
            bytes,
            pos: 0,
        }
    }

    fn err(&self, msg: impl Into<String>) -> SphinxError {
        SphinxError::Format {
            file: self.file,
            msg: msg.into(),
        }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| self.err(format!("ends early at byte {}", self.pos)))?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    fn i32(&mut self) -> Result<i32> {
        let b = self.take(4)?;
        Ok(i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn count(&mut self, what: &str, max: usize) -> Result<usize> {
        let v = self.i32()?;
        usize::try_from(v)
            .ok()
            .filter(|&n| n <= max)
            .ok_or_else(|| self.err(format!("{what} {v} out of range")))
    }

    fn u16(&mut self) -> Result<u16> {
        let b = self.take(2)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }

    fn f32s(&mut self, n: usize) -> Result<Vec<f32>> {
        let b = self.take(n.checked_mul(4).ok_or_else(|| self.err("size overflow"))?)?;
        let v: Vec<f32> = b
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        if v.iter().any(|x| !x.is_finite()) {
            return Err(self.err("holds a NaN or infinite value"));
        }
        Ok(v)
    }

    /// Skips a Sphinx-3 text header (`s3` … `endhdr\n`) and checks the byte-order marker.
    fn s3_header(&mut self) -> Result<()> {
        const END: &[u8] = b"endhdr\n";
        let at = self
            .bytes
            .windows(END.len())
            .position(|w| w == END)
            .filter(|_| self.bytes.starts_with(b"s3\n"))
            .ok_or_else(|| self.err("no Sphinx-3 header (`s3` … `endhdr`)"))?;
        self.pos = at + END.len();
        let magic = self.i32()? as u32;
        if magic != 0x1122_3344 {
            return Err(self.err(format!(
                "byte-order marker {magic:#x}: only little-endian files are read"
            )));
        }
        Ok(())
    }
}

/// The model definition: phones, triphones, senone sequences.
#[derive(Debug, Clone)]
pub struct Mdef {
    /// CI phone names, sorted (Sphinx's order).
    pub ciphones: Vec<String>,
    /// Whether each CI phone is a filler (silence, noise).
    pub filler: Vec<bool>,
    /// Number of senones (CI first).
    pub n_sen: usize,
    /// Senone sequence and transition matrix of every phone (CI phones first, then triphones).
    pub phones: Vec<([u16; N_EMIT], usize)>,
    /// The key ([`triphone_key`]) of every triphone, in file order (`phones[ci + i]`).
    triphone_keys: Vec<u32>,
    /// Triphones as `(key, index into phones)` sorted by key, looked up by binary search; sorted
    /// on first use, as only forced alignment needs them (the model loads on every run).
    triphones: std::sync::OnceLock<Vec<(u32, u32)>>,
    /// The codebook (CI phone) of every senone.
    pub sen2cb: Vec<u8>,
    /// Id of `SIL`.
    pub sil: usize,
}

impl Mdef {
    /// Reads a binary `mdef`.
    pub fn parse(bytes: &[u8]) -> Result<Self> {
        let mut r = Reader::new("mdef", bytes);
        if r.take(4)? != b"BMDF" {
            return Err(r.err("not a binary model definition (no `BMDF` marker)"));
        }
        let _version = r.i32()?;
        let hdr = r.count("header length", bytes.len())?;
        r.take(hdr)?;
        const MAX: usize = 1 << 24;
        let n_ci = r.count("CI phone count", 255)?;
        let n_phone = r.count("phone count", MAX)?;
        let n_emit = r.count("emitting states", 16)?;
        if n_emit != N_EMIT {
            return Err(r.err(format!("{n_emit} emitting states per phone, 3 expected")));
        }
        let _n_ci_sen = r.count("CI senone count", MAX)?;
        let n_sen = r.count("senone count", u16::MAX as usize)?;
        let n_tmat = r.count("transition matrix count", MAX)?;
        let n_sseq = r.count("senone sequence count", MAX)?;
        let _n_ctx = r.count("context count", 16)?;
        let n_cd_tree = r.count("tree size", MAX)?;
        let _sil = r.i32()?;
        let names_start = r.pos;
        let mut ciphones = Vec::with_capacity(n_ci);
        for _ in 0..n_ci {
            let rest = &bytes[r.pos..];
            let len = rest
                .iter()
                .position(|&b| b == 0)
                .ok_or_else(|| r.err("unterminated phone name"))?;
            let name = std::str::from_utf8(&rest[..len])
                .map_err(|_| r.err("phone name is not UTF-8"))?
                .to_string();
            r.take(len + 1)?;
            ciphones.push(name);
        }
        let used = r.pos - names_start;
        r.take(((used + 3) & !3) - used)?;
        r.take(n_cd_tree.checked_mul(8).ok_or_else(|| r.err("tree size"))?)?;
        let mut raw = Vec::with_capacity(n_phone);
        for _ in 0..n_phone {
            let ssid = r.count("senone sequence id", n_sseq.saturating_sub(1))?;
            let tmat = r.count("transition matrix id", n_tmat.saturating_sub(1))?;
            let info = r.take(4)?;
            raw.push((ssid, tmat, [info[0], info[1], info[2], info[3]]));
        }
        let sseq_size = r.count("senone sequence size", MAX)?;
        if sseq_size != n_sseq * N_EMIT {
            return Err(r.err("senone sequences of unequal length are not supported"));
        }
        let mut sseq = Vec::with_capacity(n_sseq);
        for _ in 0..n_sseq {
            let mut s = [0u16; N_EMIT];
            for x in &mut s {
                *x = r.u16()?;
                if *x as usize >= n_sen {
                    return Err(r.err(format!("senone {x} beyond {n_sen}")));
                }
            }
            sseq.push(s);
        }
        let mut filler = vec![false; n_ci];
        let mut triphone_keys = Vec::with_capacity(n_phone.saturating_sub(n_ci));
        let mut sen2cb = vec![u8::MAX; n_sen];
        let mut phones = Vec::with_capacity(n_phone);
        for (p, &(ssid, tmat, info)) in raw.iter().enumerate() {
            let base = if p < n_ci {
                filler[p] = info[0] != 0;
                p
            } else {
                let pos = match info[0] {
                    0 => WordPos::Internal,
                    1 => WordPos::Begin,
                    2 => WordPos::End,
                    3 => WordPos::Single,
                    w => return Err(r.err(format!("word position {w}"))),
                };
                if info[1..].iter().any(|&c| c as usize >= n_ci) {
                    return Err(r.err("triphone context beyond the CI phones"));
                }
                triphone_keys.push(triphone_key(info[1], info[2], info[3], pos));
                info[1] as usize
            };
            for &s in &sseq[ssid] {
                sen2cb[s as usize] = base as u8;
            }
            phones.push((sseq[ssid], tmat));
        }
        if sen2cb.contains(&u8::MAX) {
            return Err(r.err("a senone belongs to no phone"));
        }
        let sil = ciphones
            .iter()
            .position(|p| p == "SIL")
            .ok_or_else(|| r.err("no SIL phone"))?;
        Ok(Mdef {
            ciphones,
            filler,
            n_sen,
            phones,
            triphone_keys,
            triphones: Default::default(),
            sen2cb,
            sil,
        })
    }

    /// Id of a CI phone by name.
    pub fn ci(&self, name: &str) -> Option<usize> {
        self.ciphones.iter().position(|p| p == name)
    }

    /// The phone (index into [`Mdef::phones`]) of `base` between `left` and `right` at a word
    /// position; the CI phone when the model has no such triphone (fillers as context are
    /// silence, as in pocketsphinx).
    pub fn triphone(&self, base: usize, left: usize, right: usize, pos: WordPos) -> usize {
        let ctx = |c: usize| if self.filler[c] { self.sil } else { c };
        if self.filler[base] {
            return base;
        }
        let key = triphone_key(base as u8, ctx(left) as u8, ctx(right) as u8, pos);
        let triphones = self.triphones.get_or_init(|| {
            let n_ci = self.ciphones.len();
            let mut t: Vec<(u32, u32)> = (self.triphone_keys.iter().enumerate())
                .map(|(i, &k)| (k, (n_ci + i) as u32))
                .collect();
            t.sort_unstable();
            t
        });
        match triphones.binary_search_by_key(&key, |t| t.0) {
            Ok(i) => triphones[i].1 as usize,
            Err(_) => base,
        }
    }
}

/// Gaussian codebooks: one per CI phone and feature stream, `n_density` diagonal Gaussians
/// each. The log density is kept expanded as a quadratic in the observation,
/// `ln N(x) = c + Σ_d (a_d x_d² + b_d x_d)` with `a = −1/(2σ²)`, `b = μ/σ²`,
/// `c = −½ Σ (ln 2πσ² + μ²/σ²)`, so that a frame costs two fused multiply-adds per density and
/// dimension; `a` and `b` are stored dimension-major (`[cb][stream][dim][density]`), the
/// densities of a dimension contiguous for the vector kernel.
#[derive(Debug, Clone)]
pub struct Codebooks {
    pub n_cb: usize,
    pub n_stream: usize,
    pub n_density: usize,
    /// Length of every stream's vector.
    pub veclen: Vec<usize>,
    /// `−1/(2σ²)`, `[cb][stream][dim][density]`.
    pub quad: Vec<f32>,
    /// `μ/σ²`, same layout.
    pub lin: Vec<f32>,
    /// The constant of every Gaussian, `[cb][stream][density]`.
    pub konst: Vec<f32>,
}

/// Variances below this are floored (pocketsphinx's `-varfloor`).
pub const VAR_FLOOR: f32 = 1e-4;

impl Codebooks {
    /// Reads `means` and `variances`.
    pub fn parse(means: &[u8], variances: &[u8]) -> Result<Self> {
        let (shape, m) = read_gau("means", means)?;
        let (vshape, v) = read_gau("variances", variances)?;
        if shape != vshape {
            return Err(SphinxError::Inconsistent(
                "means and variances differ in shape".into(),
            ));
        }
        let (n_cb, n_density, veclen) = shape;
        let n_stream = veclen.len();
        let total: usize = veclen.iter().sum();
        let mut quad = vec![0f32; n_cb * n_density * total];
        let mut lin = vec![0f32; quad.len()];
        let mut konst = vec![0f32; n_cb * n_stream * n_density];
        // Files are `[cb][stream][density][dim]`; the stream offsets are the same in both.
        let mut src = 0;
        let mut dst_base = 0;
        for cb in 0..n_cb {
            for (f, &len) in veclen.iter().enumerate() {
                for k in 0..n_density {
                    let mut c = 0f64;
                    for d in 0..len {
                        let var = f64::from(v[src + d].max(VAR_FLOOR));
                        let mu = f64::from(m[src + d]);
                        let at = dst_base + d * n_density + k;
                        quad[at] = (-0.5 / var) as f32;
                        lin[at] = (mu / var) as f32;
                        c += (2.0 * std::f64::consts::PI * var).ln() + mu * mu / var;
                    }
                    konst[(cb * n_stream + f) * n_density + k] = (-0.5 * c) as f32;
                    src += len;
                }
                dst_base += len * n_density;
            }
        }
        Ok(Codebooks {
            n_cb,
            n_stream,
            n_density,
            veclen,
            quad,
            lin,
            konst,
        })
    }

    /// Offset of codebook `cb`, stream `f` in [`Codebooks::quad`] and [`Codebooks::lin`].
    pub fn offset(&self, cb: usize, f: usize) -> usize {
        let total: usize = self.veclen.iter().sum();
        let before: usize = self.veclen[..f].iter().sum();
        (cb * total + before) * self.n_density
    }
}

type GauShape = (usize, usize, Vec<usize>);

fn read_gau(file: &'static str, bytes: &[u8]) -> Result<(GauShape, Vec<f32>)> {
    let mut r = Reader::new(file, bytes);
    r.s3_header()?;
    let n_cb = r.count("codebook count", 4096)?;
    let n_feat = r.count("stream count", 16)?;
    let n_density = r.count("density count", 1 << 16)?;
    let mut veclen = Vec::with_capacity(n_feat);
    for _ in 0..n_feat {
        veclen.push(r.count("vector length", 1024)?);
    }
    let n = r.count("float count", bytes.len() / 4)?;
    if n != n_cb * n_density * veclen.iter().sum::<usize>() {
        return Err(r.err("float count does not match the shape"));
    }
    let data = r.f32s(n)?;
    Ok(((n_cb, n_density, veclen), data))
}

/// Mixture weights, `[senone][stream][density]`: one senone's weights lie together, as the
/// scorer reads them (the file stores them `[stream][density][senone]`).
#[derive(Debug, Clone)]
pub struct MixtureWeights {
    pub n_stream: usize,
    pub n_density: usize,
    pub n_sen: usize,
    /// The quantised weights (negated logs, base 1.0001, shifted by 10 bits).
    pub q: Vec<u8>,
    /// The weight of each quantised value.
    linear: [f32; 256],
}

/// Natural log of one step of the quantised weights: `ln(1.0001) · 2^10`.
pub const MIXW_LOG_STEP: f32 = 0.102_395_41;

impl MixtureWeights {
    /// Reads a `sendump` of 8-bit weights without a cluster codebook.
    pub fn parse(bytes: &[u8]) -> Result<Self> {
        let mut r = Reader::new("sendump", bytes);
        let (mut n_feat, mut clusters) = (None, 0usize);
        loop {
            let len = r.count("header string length", 4096)?;
            if len == 0 {
                break;
            }
            let s = r.take(len)?;
            let s = String::from_utf8_lossy(&s[..len - 1]).into_owned();
            if let Some(v) = s.strip_prefix("feature_count ") {
                n_feat = v.trim().parse::<usize>().ok();
            }
            if let Some(v) = s.strip_prefix("cluster_count ") {
                clusters = v.trim().parse().unwrap_or(usize::MAX);
            }
        }
        if clusters != 0 {
            return Err(r.err("clustered (4-bit) weights are not supported"));
        }
        let n_stream = n_feat.ok_or_else(|| r.err("no feature_count"))?;
        let n_density = r.count("rows", 1 << 16)?;
        let n_sen = r.count("columns", u16::MAX as usize)?;
        let stored = r
            .take(n_stream * n_density * n_sen)
            .map_err(|_| r.err("weights end early"))?;
        let mut q = vec![0u8; stored.len()];
        for f in 0..n_stream {
            for k in 0..n_density {
                let row = &stored[(f * n_density + k) * n_sen..][..n_sen];
                for (s, &v) in row.iter().enumerate() {
                    q[(s * n_stream + f) * n_density + k] = v;
                }
            }
        }
        let linear = std::array::from_fn(|v| (-MIXW_LOG_STEP * v as f32).exp());
        Ok(MixtureWeights {
            n_stream,
            n_density,
            n_sen,
            q,
            linear,
        })
    }

    /// ln w of density `k` of stream `f` in senone `s`.
    pub fn ln(&self, f: usize, k: usize, s: usize) -> f32 {
        -MIXW_LOG_STEP * f32::from(self.q[(s * self.n_stream + f) * self.n_density + k])
    }

    /// The weights of senone `s` on stream `f`, by density.
    #[inline]
    pub fn row(&self, s: usize, f: usize) -> &[u8] {
        &self.q[(s * self.n_stream + f) * self.n_density..][..self.n_density]
    }

    /// The weight a quantised value stands for.
    #[inline]
    pub fn linear(&self, q: u8) -> f32 {
        self.linear[q as usize]
    }
}

/// Transition matrices as natural logs: `[tmat][from emitting state][to state]`, the last
/// "to" the exit; `-inf` where no transition is. Each row is normalised on reading.
#[derive(Debug, Clone)]
pub struct Transitions {
    pub log: Vec<[[f32; N_EMIT + 1]; N_EMIT]>,
}

impl Transitions {
    /// Reads `transition_matrices`.
    pub fn parse(bytes: &[u8]) -> Result<Self> {
        let mut r = Reader::new("transition_matrices", bytes);
        r.s3_header()?;
        let n = r.count("matrix count", 1 << 20)?;
        let src = r.count("rows", 16)?;
        let dst = r.count("columns", 16)?;
        if src != N_EMIT || dst != N_EMIT + 1 {
            return Err(r.err(format!("{src}x{dst} matrices, 3x4 expected")));
        }
        let count = r.count("float count", bytes.len() / 4)?;
        if count != n * src * dst {
            return Err(r.err("float count does not match the shape"));
        }
        let v = r.f32s(count)?;
        let log = v
            .chunks_exact(src * dst)
            .map(|m| {
                // Rows are stored as counts (the trainer's), not always normalised.
                let mut out = [[f32::NEG_INFINITY; N_EMIT + 1]; N_EMIT];
                for (i, row) in out.iter_mut().enumerate() {
                    let r = &m[i * dst..(i + 1) * dst];
                    let sum: f64 = r.iter().map(|&p| f64::from(p.max(0.0))).sum();
                    for (o, &p) in row.iter_mut().zip(r) {
                        if p > 0.0 && sum > 0.0 {
                            *o = (f64::from(p) / sum).ln() as f32;
                        }
                    }
                }
                out
            })
            .collect();
        Ok(Transitions { log })
    }
}

/// A whole acoustic model.
#[derive(Debug, Clone)]
pub struct AcousticModel {
    pub mdef: Mdef,
    pub codebooks: Codebooks,
    pub mixw: MixtureWeights,
    pub tmat: Transitions,
}

/// The bytes of a model's files.
pub struct ModelFiles<'a> {
    pub mdef: &'a [u8],
    pub means: &'a [u8],
    pub variances: &'a [u8],
    pub sendump: &'a [u8],
    pub transition_matrices: &'a [u8],
}

impl AcousticModel {
    /// Reads a PTM model and checks that its files agree.
    pub fn parse(files: &ModelFiles) -> Result<Self> {
        let mdef = Mdef::parse(files.mdef)?;
        let codebooks = Codebooks::parse(files.means, files.variances)?;
        let mixw = MixtureWeights::parse(files.sendump)?;
        let tmat = Transitions::parse(files.transition_matrices)?;
        let bad = |m: String| Err(SphinxError::Inconsistent(m));
        if codebooks.n_cb != mdef.ciphones.len() {
            return bad(format!(
                "{} codebooks for {} CI phones: not a phonetically-tied model",
                codebooks.n_cb,
                mdef.ciphones.len()
            ));
        }
        if mixw.n_sen != mdef.n_sen
            || mixw.n_stream != codebooks.n_stream
            || mixw.n_density != codebooks.n_density
        {
            return bad("mixture weights do not match the senones or codebooks".into());
        }
        if mdef.phones.iter().any(|&(_, t)| t >= tmat.log.len()) {
            return bad("a phone's transition matrix is missing".into());
        }
        Ok(AcousticModel {
            mdef,
            codebooks,
            mixw,
            tmat,
        })
    }
}
