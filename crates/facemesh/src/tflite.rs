//! A TFLite interpreter for the operators MediaPipe's face detector and face mesh use.
//!
//! `tract-tflite` (0.21.19 and 0.23.9 both tried) refuses both graphs: it has no `DEQUANTIZE`
//! (the weights are stored as float16 and widened by that operator) and no `PRELU`, and its
//! operator registry is private, so they cannot be added from outside without forking it.
//! The two graphs need nine operators in all, NHWC, batch 1: `CONV_2D`, `DEPTHWISE_CONV_2D`,
//! `ADD`, `MAX_POOL_2D`, `PAD`, `RELU`, `PRELU`, `RESHAPE`, `CONCATENATION`, plus `DEQUANTIZE`
//! of constants, which is done once at load. Every operator's output shape is computed and
//! checked against the one the file declares, so a misread option is an error at load time.
//! Convolutions are matrix products on faer (im2col for the 3×3 and 5×5 ones).
//!
//! faer picks AVX kernels at run time and may return with the upper AVX state dirty, which
//! on Intel cores slows the SSE code that runs next (`mouthsync_models::linalg::faer_op`
//! clears it after each product). This crate forbids `unsafe` and does not depend on
//! `models`; on this machine's AMD cores there is no such penalty. A caller that mixes the
//! tracker with hot SSE code on Intel can run the tracking inside `faer_op`.

use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};

use crate::error::{FaceMeshError, Result};
use crate::flat::Table;

// BuiltinOperator codes of TFLite's schema.
const ADD: i32 = 0;
const CONCATENATION: i32 = 2;
const CONV_2D: i32 = 3;
const DEPTHWISE_CONV_2D: i32 = 4;
const DEQUANTIZE: i32 = 6;
const MAX_POOL_2D: i32 = 17;
const RELU: i32 = 19;
const RESHAPE: i32 = 22;
const PAD: i32 = 34;
const PRELU: i32 = 54;
/// `deprecated_builtin_code` says this when the real code is in `builtin_code`.
const PLACEHOLDER_FOR_GREATER_OP_CODES: i32 = 127;

// TensorType codes.
const FLOAT32: u8 = 0;
const FLOAT16: u8 = 1;
const INT32: u8 = 2;

/// Padding mode of a convolution or pooling.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Padding {
    Same,
    Valid,
}

/// Fused activation of a convolution or addition.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Act {
    None,
    Relu,
    Relu6,
}

impl Act {
    fn from_code(code: u8) -> Result<Self> {
        match code {
            0 => Ok(Act::None),
            1 => Ok(Act::Relu),
            3 => Ok(Act::Relu6),
            c => Err(FaceMeshError::Unsupported(format!("fused activation {c}"))),
        }
    }

    fn apply(self, v: &mut [f32]) {
        match self {
            Act::None => {}
            Act::Relu => v.iter_mut().for_each(|x| *x = x.max(0.0)),
            Act::Relu6 => v.iter_mut().for_each(|x| *x = x.clamp(0.0, 6.0)),
        }
    }
}

/// A window's geometry: kernel, stride, padding before (top/left), output size.
#[derive(Clone, Copy, Debug)]
struct Window {
    kh: usize,
    kw: usize,
    sh: usize,
    sw: usize,
    pad_top: usize,
    pad_left: usize,
    oh: usize,
    ow: usize,
}

impl Window {
    fn new(
        (ih, iw): (usize, usize),
        (kh, kw): (usize, usize),
        (sh, sw): (usize, usize),
        padding: Padding,
    ) -> Result<Self> {
        if sh == 0 || sw == 0 || kh == 0 || kw == 0 {
            return Err(FaceMeshError::BadModel("zero stride or kernel".into()));
        }
        // TFLite's rule: SAME gives ceil(in / stride) with the odd pixel of padding after.
        let (oh, ow, pad_top, pad_left) = match padding {
            Padding::Same => {
                let oh = ih.div_ceil(sh);
                let ow = iw.div_ceil(sw);
                let ph = ((oh - 1) * sh + kh).saturating_sub(ih);
                let pw = ((ow - 1) * sw + kw).saturating_sub(iw);
                (oh, ow, ph / 2, pw / 2)
            }
            Padding::Valid => {
                if ih < kh || iw < kw {
                    return Err(FaceMeshError::Shape("kernel larger than input".into()));
                }
                ((ih - kh) / sh + 1, (iw - kw) / sw + 1, 0, 0)
            }
        };
        Ok(Window {
            kh,
            kw,
            sh,
            sw,
            pad_top,
            pad_left,
            oh,
            ow,
        })
    }

    /// The input row of output row `y`, kernel row `ky` (`None` in the padding).
    fn in_y(&self, y: usize, ky: usize, ih: usize) -> Option<usize> {
        (y * self.sh + ky)
            .checked_sub(self.pad_top)
            .filter(|&v| v < ih)
    }

    fn in_x(&self, x: usize, kx: usize, iw: usize) -> Option<usize> {
        (x * self.sw + kx)
            .checked_sub(self.pad_left)
            .filter(|&v| v < iw)
    }

    /// Calls `f(out_pixel, tap, in_pixel)` for every kernel tap (`ky·kw + kx`) of every
    /// output pixel that falls inside the `ih × iw` input (pixels numbered row-major).
    fn each_tap(&self, ih: usize, iw: usize, mut f: impl FnMut(usize, usize, usize)) {
        for y in 0..self.oh {
            for x in 0..self.ow {
                for ky in 0..self.kh {
                    let Some(sy) = self.in_y(y, ky, ih) else {
                        continue;
                    };
                    for kx in 0..self.kw {
                        if let Some(sx) = self.in_x(x, kx, iw) {
                            f(y * self.ow + x, ky * self.kw + kx, sy * iw + sx);
                        }
                    }
                }
            }
        }
    }
}

#[derive(Clone, Debug)]
enum Op {
    /// A convolution, or a depthwise one (one filter per channel).
    Conv {
        input: usize,
        /// `[cout][kh][kw][cin]`, TFLite's layout; `[1][kh][kw][c]` when depthwise.
        filter: usize,
        bias: Option<usize>,
        win: Window,
        act: Act,
        depthwise: bool,
    },
    Add {
        a: usize,
        b: usize,
        act: Act,
    },
    MaxPool {
        input: usize,
        win: Window,
    },
    /// Zero padding of an `[h][w][c]` tensor: before/after per axis.
    Pad {
        input: usize,
        pads: [[usize; 2]; 3],
    },
    Relu {
        input: usize,
    },
    Prelu {
        input: usize,
        alpha: usize,
    },
    /// Same data, new shape.
    Reshape {
        input: usize,
    },
    Concat {
        inputs: Vec<usize>,
        axis: usize,
    },
}

/// A loaded graph: constant tensors, operators in execution order, shapes.
#[derive(Clone, Debug)]
pub(crate) struct Graph {
    shapes: Vec<Vec<usize>>,
    consts: Vec<Option<Vec<f32>>>,
    ops: Vec<(Op, usize)>,
    input: usize,
    outputs: Vec<usize>,
}

fn bad(what: impl Into<String>) -> FaceMeshError {
    FaceMeshError::BadModel(what.into())
}

fn shape_err(what: impl Into<String>) -> FaceMeshError {
    FaceMeshError::Shape(what.into())
}

/// IEEE half → single precision.
fn f16_to_f32(h: u16) -> f32 {
    let sign = u32::from(h >> 15) << 31;
    let exp = u32::from((h >> 10) & 0x1f);
    let mant = u32::from(h & 0x3ff);
    let bits = match (exp, mant) {
        (0, 0) => sign,
        (0, m) => {
            // Subnormal: renormalise.
            let shift = m.leading_zeros() - 21;
            let m = (m << shift) & 0x3ff;
            sign | ((113 - shift) << 23) | (m << 13)
        }
        (31, 0) => sign | 0x7f80_0000,
        (31, m) => sign | 0x7f80_0000 | (m << 13),
        (e, m) => sign | ((e + 112) << 23) | (m << 13),
    };
    f32::from_bits(bits)
}

/// The `[h][w][c]` of a rank-4 batch-1 shape (or rank 3).
fn hwc(shape: &[usize]) -> Result<(usize, usize, usize)> {
    match *shape {
        [1, h, w, c] | [h, w, c] => Ok((h, w, c)),
        _ => Err(shape_err(format!(
            "expected a 1×H×W×C tensor, got {shape:?}"
        ))),
    }
}

impl Graph {
    /// Reads a TFLite flatbuffer.
    pub(crate) fn from_bytes(buf: &[u8]) -> Result<Self> {
        let model = Table::root(buf)?;
        let codes = model.tables(1)?;
        let subgraphs = model.tables(2)?;
        let buffers = model.tables(4)?;
        let g = subgraphs
            .first()
            .ok_or_else(|| bad("the model has no subgraph"))?;
        let tensors = g.tables(0)?;
        let n = tensors.len();
        let mut shapes = Vec::with_capacity(n);
        let mut consts: Vec<Option<Vec<f32>>> = Vec::with_capacity(n);
        let mut types = Vec::with_capacity(n);
        let mut raw_ints: Vec<Option<Vec<i32>>> = Vec::with_capacity(n);
        for t in &tensors {
            let shape: Vec<usize> = t
                .i32s(0)?
                .into_iter()
                .map(|d| usize::try_from(d).map_err(|_| bad("negative dimension")))
                .collect::<Result<_>>()?;
            let ty = t.u8(1, FLOAT32)?;
            let bi = t.u32(2, 0)? as usize;
            let data = match buffers.get(bi) {
                Some(b) => b.bytes(0)?,
                None => &[][..],
            };
            let count: usize = shape.iter().product();
            let (c, ints) = if data.is_empty() {
                (None, None)
            } else {
                match ty {
                    FLOAT32 if data.len() == 4 * count => (
                        Some(
                            data.chunks_exact(4)
                                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                                .collect(),
                        ),
                        None,
                    ),
                    FLOAT16 if data.len() == 2 * count => (
                        Some(
                            data.chunks_exact(2)
                                .map(|b| f16_to_f32(u16::from_le_bytes([b[0], b[1]])))
                                .collect(),
                        ),
                        None,
                    ),
                    INT32 if data.len() == 4 * count => (
                        None,
                        Some(
                            data.chunks_exact(4)
                                .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                                .collect(),
                        ),
                    ),
                    _ => {
                        return Err(bad(format!(
                            "constant of type {ty} with {} bytes for shape {shape:?}",
                            data.len()
                        )))
                    }
                }
            };
            shapes.push(shape);
            consts.push(c);
            types.push(ty);
            raw_ints.push(ints);
        }
        let tensor = |i: i32| -> Result<usize> {
            usize::try_from(i)
                .ok()
                .filter(|&i| i < n)
                .ok_or_else(|| bad(format!("tensor index {i} out of range")))
        };
        let inputs = g.i32s(1)?;
        let outputs = g.i32s(2)?;
        let [input] = inputs[..] else {
            return Err(bad("expected one input tensor"));
        };
        let input = tensor(input)?;
        let outputs = outputs
            .into_iter()
            .map(tensor)
            .collect::<Result<Vec<_>>>()?;

        let mut ops = Vec::new();
        for op in g.tables(3)? {
            let code_t = codes
                .get(op.u32(0, 0)? as usize)
                .ok_or_else(|| bad("operator code index out of range"))?;
            let dep = i32::from(code_t.u8(0, 0)? as i8);
            let code = if dep == PLACEHOLDER_FOR_GREATER_OP_CODES {
                code_t.i32(3, 0)?
            } else {
                dep
            };
            let ins = op
                .i32s(1)?
                .into_iter()
                .map(|i| if i < 0 { Ok(usize::MAX) } else { tensor(i) })
                .collect::<Result<Vec<_>>>()?;
            let outs = op.i32s(2)?;
            let [out] = outs[..] else {
                return Err(bad("expected one output per operator"));
            };
            let out = tensor(out)?;
            let opts = op.table(4)?;
            let in_at = |k: usize| -> Result<usize> {
                ins.get(k)
                    .copied()
                    .filter(|&i| i != usize::MAX)
                    .ok_or_else(|| bad(format!("operator {code} lacks input {k}")))
            };
            let opt_u8 = |id: usize, d: u8| opts.map_or(Ok(d), |o| o.u8(id, d));
            let opt_i32 = |id: usize, d: i32| opts.map_or(Ok(d), |o| o.i32(id, d));
            let padding = |id: usize| -> Result<Padding> {
                match opt_u8(id, 0)? {
                    0 => Ok(Padding::Same),
                    1 => Ok(Padding::Valid),
                    p => Err(FaceMeshError::Unsupported(format!("padding {p}"))),
                }
            };
            let pos = |v: i32| -> Result<usize> {
                usize::try_from(v)
                    .ok()
                    .filter(|&v| v > 0)
                    .ok_or_else(|| bad("non-positive stride"))
            };
            let need_const = |i: usize, what: &str| -> Result<()> {
                if consts[i].is_none() {
                    return Err(FaceMeshError::Unsupported(format!(
                        "{what} that is not a constant"
                    )));
                }
                Ok(())
            };
            let bias_of = |k: usize| -> Result<Option<usize>> {
                match ins.get(k) {
                    Some(&b) if b != usize::MAX => {
                        need_const(b, "a bias")?;
                        Ok(Some(b))
                    }
                    _ => Ok(None),
                }
            };
            // Both convolutions: padding in option 0, strides in 1 (w) and 2 (h), a constant
            // `[_, kh, kw, depth]` filter whose depth is the input's.
            let conv_window = |input: usize, filter: usize| -> Result<Window> {
                need_const(filter, "a convolution filter")?;
                let (ih, iw, ic) = hwc(&shapes[input])?;
                let [_, kh, kw, fc] = shapes[filter][..] else {
                    return Err(shape_err("convolution filter is not 4-D"));
                };
                if fc != ic {
                    return Err(shape_err("filter depth differs from the input's"));
                }
                let strides = (pos(opt_i32(2, 1)?)?, pos(opt_i32(1, 1)?)?);
                Window::new((ih, iw), (kh, kw), strides, padding(0)?)
            };
            let built = match code {
                DEQUANTIZE => {
                    // Float16 weights widened: done here, once.
                    let src = in_at(0)?;
                    need_const(src, "a dequantised tensor")?;
                    consts[out] = consts[src].clone();
                    continue;
                }
                CONV_2D | DEPTHWISE_CONV_2D => {
                    let (input, filter) = (in_at(0)?, in_at(1)?);
                    let depthwise = code == DEPTHWISE_CONV_2D;
                    // Depthwise options have the depth multiplier where a convolution's have
                    // its activation, so the later fields sit one further.
                    let (act_field, dilation_field) = if depthwise { (4, 5) } else { (3, 4) };
                    if depthwise && (opt_i32(3, 1)? != 1 || shapes[filter].first() != Some(&1)) {
                        return Err(FaceMeshError::Unsupported("depth multiplier ≠ 1".into()));
                    }
                    if opt_i32(dilation_field, 1)? != 1 || opt_i32(dilation_field + 1, 1)? != 1 {
                        return Err(FaceMeshError::Unsupported("dilated convolution".into()));
                    }
                    Op::Conv {
                        input,
                        filter,
                        bias: bias_of(2)?,
                        win: conv_window(input, filter)?,
                        act: Act::from_code(opt_u8(act_field, 0)?)?,
                        depthwise,
                    }
                }
                ADD => Op::Add {
                    a: in_at(0)?,
                    b: in_at(1)?,
                    act: Act::from_code(opt_u8(0, 0)?)?,
                },
                MAX_POOL_2D => {
                    let input = in_at(0)?;
                    if opt_u8(5, 0)? != 0 {
                        return Err(FaceMeshError::Unsupported(
                            "fused pooling activation".into(),
                        ));
                    }
                    let (ih, iw, _) = hwc(&shapes[input])?;
                    let k = (pos(opt_i32(4, 0)?)?, pos(opt_i32(3, 0)?)?);
                    let s = (pos(opt_i32(2, 1)?)?, pos(opt_i32(1, 1)?)?);
                    Op::MaxPool {
                        input,
                        win: Window::new((ih, iw), k, s, padding(0)?)?,
                    }
                }
                PAD => {
                    let (input, p) = (in_at(0)?, in_at(1)?);
                    let pads = raw_ints[p]
                        .as_ref()
                        .ok_or_else(|| FaceMeshError::Unsupported("non-constant padding".into()))?;
                    let pads: Vec<usize> = pads
                        .iter()
                        .map(|&v| usize::try_from(v).map_err(|_| bad("negative padding")))
                        .collect::<Result<_>>()?;
                    let [0, 0, t, b, l, r, c0, c1] = pads[..] else {
                        return Err(FaceMeshError::Unsupported(
                            "padding other than 4-D without batch padding".into(),
                        ));
                    };
                    Op::Pad {
                        input,
                        pads: [[t, b], [l, r], [c0, c1]],
                    }
                }
                RELU => Op::Relu { input: in_at(0)? },
                PRELU => {
                    let (input, alpha) = (in_at(0)?, in_at(1)?);
                    need_const(alpha, "a PReLU slope")?;
                    Op::Prelu { input, alpha }
                }
                RESHAPE => Op::Reshape { input: in_at(0)? },
                CONCATENATION => {
                    if opt_u8(1, 0)? != 0 {
                        return Err(FaceMeshError::Unsupported("fused concat activation".into()));
                    }
                    let rank = shapes[out].len() as i32;
                    let axis = opt_i32(0, 0)?;
                    let axis = if axis < 0 { axis + rank } else { axis };
                    let axis = usize::try_from(axis)
                        .ok()
                        .filter(|&a| a < rank as usize)
                        .ok_or_else(|| bad("concatenation axis out of range"))?;
                    Op::Concat {
                        inputs: ins.clone(),
                        axis,
                    }
                }
                other => {
                    return Err(FaceMeshError::Unsupported(format!(
                        "builtin operator {other}"
                    )));
                }
            };
            ops.push((built, out));
        }
        let graph = Graph {
            shapes,
            consts,
            ops,
            input,
            outputs,
        };
        graph.check_shapes()?;
        Ok(graph)
    }

    /// The declared shape of the input.
    pub(crate) fn input_shape(&self) -> &[usize] {
        &self.shapes[self.input]
    }

    /// Recomputes every operator's output shape and compares it with the declared one.
    fn check_shapes(&self) -> Result<()> {
        let n = |i: usize| self.shapes[i].iter().product::<usize>();
        for (op, out) in &self.ops {
            let want = &self.shapes[*out];
            let got: Vec<usize> = match op {
                Op::Conv {
                    input,
                    filter,
                    win,
                    bias,
                    depthwise,
                    ..
                } => {
                    let cout = if *depthwise {
                        hwc(&self.shapes[*input])?.2
                    } else {
                        self.shapes[*filter][0]
                    };
                    if bias.is_some_and(|b| n(b) != cout) {
                        return Err(shape_err("bias length differs from the output depth"));
                    }
                    vec![1, win.oh, win.ow, cout]
                }
                Op::MaxPool { input, win } => {
                    vec![1, win.oh, win.ow, hwc(&self.shapes[*input])?.2]
                }
                Op::Add { a, b, .. } => {
                    if self.shapes[*a] != self.shapes[*b] {
                        return Err(FaceMeshError::Unsupported("broadcasting addition".into()));
                    }
                    self.shapes[*a].clone()
                }
                Op::Pad { input, pads } => {
                    let (h, w, c) = hwc(&self.shapes[*input])?;
                    vec![
                        1,
                        h + pads[0][0] + pads[0][1],
                        w + pads[1][0] + pads[1][1],
                        c + pads[2][0] + pads[2][1],
                    ]
                }
                Op::Relu { input } => self.shapes[*input].clone(),
                Op::Prelu { input, alpha } => {
                    let c = *self.shapes[*input].last().unwrap_or(&0);
                    if n(*alpha) != c {
                        return Err(FaceMeshError::Unsupported(
                            "PReLU slope not one per channel".into(),
                        ));
                    }
                    self.shapes[*input].clone()
                }
                Op::Reshape { input } => {
                    if n(*input) != n(*out) {
                        return Err(shape_err("reshape changes the element count"));
                    }
                    want.clone()
                }
                Op::Concat { inputs, axis } => {
                    let first = &self.shapes[inputs[0]];
                    let mut s = first.clone();
                    s[*axis] = 0;
                    for &i in inputs {
                        let si = &self.shapes[i];
                        let same = si.len() == first.len()
                            && (0..si.len()).all(|d| d == *axis || si[d] == first[d]);
                        if !same {
                            return Err(shape_err("concatenated shapes differ"));
                        }
                        s[*axis] += si[*axis];
                    }
                    s
                }
            };
            let squeeze = |s: &[usize]| s.iter().copied().filter(|&d| d != 1).collect::<Vec<_>>();
            if squeeze(&got) != squeeze(want) {
                return Err(shape_err(format!(
                    "an operator computes {got:?} where the file says {want:?}"
                )));
            }
        }
        Ok(())
    }

    /// Runs the graph on `input` (laid out as the input tensor's shape); the outputs in the
    /// file's order.
    pub(crate) fn run(&self, input: Vec<f32>) -> Result<Vec<Vec<f32>>> {
        let count: usize = self.shapes[self.input].iter().product();
        if input.len() != count {
            return Err(shape_err(format!(
                "input of {} values for a tensor of {count}",
                input.len()
            )));
        }
        let mut vals: Vec<Option<Vec<f32>>> = vec![None; self.shapes.len()];
        vals[self.input] = Some(input);
        // Last use of every activation, to free it early (the big early layers).
        let mut last_use = vec![0usize; self.shapes.len()];
        for (k, (op, _)) in self.ops.iter().enumerate() {
            for i in op_inputs(op) {
                last_use[i] = k;
            }
        }
        for &o in &self.outputs {
            last_use[o] = usize::MAX;
        }
        for (k, (op, out)) in self.ops.iter().enumerate() {
            let result = {
                let get = |i: usize| -> Result<&[f32]> {
                    vals[i]
                        .as_deref()
                        .or(self.consts[i].as_deref())
                        .ok_or_else(|| bad(format!("tensor {i} used before it is computed")))
                };
                let konst = |i: usize| -> &[f32] { self.consts[i].as_deref().unwrap_or(&[]) };
                match op {
                    Op::Conv {
                        input,
                        filter,
                        bias,
                        win,
                        act,
                        depthwise,
                    } => {
                        let dims = hwc(&self.shapes[*input])?;
                        let (x, f) = (get(*input)?, konst(*filter));
                        let (mut y, cout) = if *depthwise {
                            (depthwise_conv(x, dims, f, win), dims.2)
                        } else {
                            let cout = self.shapes[*filter][0];
                            (conv(x, dims, f, cout, win), cout)
                        };
                        add_bias(&mut y, bias.map(konst), cout);
                        act.apply(&mut y);
                        y
                    }
                    Op::Add { a, b, act } => {
                        let mut y: Vec<f32> =
                            get(*a)?.iter().zip(get(*b)?).map(|(x, z)| x + z).collect();
                        act.apply(&mut y);
                        y
                    }
                    Op::MaxPool { input, win } => {
                        max_pool(get(*input)?, hwc(&self.shapes[*input])?, win)
                    }
                    Op::Pad { input, pads } => pad(get(*input)?, hwc(&self.shapes[*input])?, pads),
                    Op::Relu { input } => get(*input)?.iter().map(|x| x.max(0.0)).collect(),
                    Op::Prelu { input, alpha } => {
                        let a = konst(*alpha);
                        let mut y = get(*input)?.to_vec();
                        for px in y.chunks_exact_mut(a.len()) {
                            // max + slope · min: no branch, so it vectorises.
                            for (v, s) in px.iter_mut().zip(a) {
                                *v = v.max(0.0) + s * v.min(0.0);
                            }
                        }
                        y
                    }
                    Op::Reshape { input } => get(*input)?.to_vec(),
                    Op::Concat { inputs, axis } => {
                        let shape = &self.shapes[inputs[0]];
                        let outer: usize = shape[..*axis].iter().product();
                        let mut y = Vec::with_capacity(self.shapes[*out].iter().product());
                        let parts = inputs.iter().map(|&i| get(i)).collect::<Result<Vec<_>>>()?;
                        let inners: Vec<usize> = inputs
                            .iter()
                            .map(|&i| self.shapes[i][*axis..].iter().product())
                            .collect();
                        for o in 0..outer {
                            for (p, &inner) in parts.iter().zip(&inners) {
                                y.extend_from_slice(&p[o * inner..(o + 1) * inner]);
                            }
                        }
                        y
                    }
                }
            };
            vals[*out] = Some(result);
            for i in op_inputs(op) {
                if last_use[i] == k {
                    vals[i] = None;
                }
            }
        }
        self.outputs
            .iter()
            .map(|&o| {
                vals[o]
                    .take()
                    .ok_or_else(|| bad("an output tensor is never computed"))
            })
            .collect()
    }
}

/// The activation inputs of an operator (constants included; freeing them is a no-op).
fn op_inputs(op: &Op) -> Vec<usize> {
    match op {
        Op::Conv { input, .. }
        | Op::MaxPool { input, .. }
        | Op::Pad { input, .. }
        | Op::Relu { input }
        | Op::Prelu { input, .. }
        | Op::Reshape { input } => vec![*input],
        Op::Add { a, b, .. } => vec![*a, *b],
        Op::Concat { inputs, .. } => inputs.clone(),
    }
}

fn add_bias(y: &mut [f32], bias: Option<&[f32]>, c: usize) {
    if let Some(b) = bias {
        for px in y.chunks_exact_mut(c) {
            px.iter_mut().zip(b).for_each(|(v, b)| *v += b);
        }
    }
}

/// A convolution as `out (P × cout) = cols (P × K) · filterᵀ`, `K = kh·kw·cin`.
fn conv(
    x: &[f32],
    (ih, iw, ic): (usize, usize, usize),
    filter: &[f32],
    cout: usize,
    win: &Window,
) -> Vec<f32> {
    let p = win.oh * win.ow;
    let k = win.kh * win.kw * ic;
    let direct = win.kh == 1 && win.kw == 1 && win.sh == 1 && win.sw == 1;
    let cols_owned;
    let cols: &[f32] = if direct {
        x
    } else {
        // im2col: each output pixel's window, rows of `kh·kw·cin` in the filter's order.
        let mut cols = vec![0f32; p * k];
        win.each_tap(ih, iw, |o, tap, i| {
            cols[o * k + tap * ic..][..ic].copy_from_slice(&x[i * ic..][..ic]);
        });
        cols_owned = cols;
        &cols_owned
    };
    let mut out = vec![0f32; p * cout];
    matmul(
        MatMut::from_row_major_slice_mut(&mut out, p, cout),
        Accum::Replace,
        MatRef::from_row_major_slice(cols, p, k),
        MatRef::from_row_major_slice(filter, cout, k).transpose(),
        1.0f32,
        Par::Seq,
    );
    out
}

/// `acc[i] += src[i] * w[i]` over a pixel's channels (equal lengths, so it vectorises).
#[inline(always)]
fn fma_into(acc: &mut [f32], src: &[f32], w: &[f32]) {
    let n = acc.len().min(src.len()).min(w.len());
    let (acc, src, w) = (&mut acc[..n], &src[..n], &w[..n]);
    for i in 0..n {
        acc[i] += src[i] * w[i];
    }
}

/// The output columns `lo..hi` whose kernel column `kx` falls inside the input.
fn valid_columns(win: &Window, kx: usize, iw: usize) -> (usize, usize) {
    // x · sw + kx − pad_left ∈ [0, iw).
    let lo = win.pad_left.saturating_sub(kx).div_ceil(win.sw);
    let hi = (iw + win.pad_left)
        .saturating_sub(kx)
        .div_ceil(win.sw)
        .min(win.ow);
    (lo, hi.max(lo))
}

fn depthwise_conv(
    x: &[f32],
    (ih, iw, c): (usize, usize, usize),
    filter: &[f32],
    win: &Window,
) -> Vec<f32> {
    let mut out = vec![0f32; win.oh * win.ow * c];
    for (y, out_row) in out.chunks_exact_mut(win.ow * c).enumerate() {
        for ky in 0..win.kh {
            let Some(sy) = win.in_y(y, ky, ih) else {
                continue;
            };
            let in_row = &x[sy * iw * c..(sy + 1) * iw * c];
            for kx in 0..win.kw {
                let w = &filter[(ky * win.kw + kx) * c..][..c];
                let (lo, hi) = valid_columns(win, kx, iw);
                for xo in lo..hi {
                    let sx = xo * win.sw + kx - win.pad_left;
                    fma_into(
                        &mut out_row[xo * c..(xo + 1) * c],
                        &in_row[sx * c..(sx + 1) * c],
                        w,
                    );
                }
            }
        }
    }
    out
}

fn max_pool(x: &[f32], (ih, iw, c): (usize, usize, usize), win: &Window) -> Vec<f32> {
    let mut out = vec![f32::NEG_INFINITY; win.oh * win.ow * c];
    win.each_tap(ih, iw, |o, _, i| {
        for (a, s) in out[o * c..][..c].iter_mut().zip(&x[i * c..][..c]) {
            *a = a.max(*s);
        }
    });
    out
}

fn pad(x: &[f32], (h, w, c): (usize, usize, usize), pads: &[[usize; 2]; 3]) -> Vec<f32> {
    let (oh, ow) = (h + pads[0][0] + pads[0][1], w + pads[1][0] + pads[1][1]);
    let oc = c + pads[2][0] + pads[2][1];
    let mut out = vec![0f32; oh * ow * oc];
    for y in 0..h {
        for xx in 0..w {
            let dst = ((y + pads[0][0]) * ow + xx + pads[1][0]) * oc + pads[2][0];
            out[dst..dst + c].copy_from_slice(&x[(y * w + xx) * c..][..c]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_precision_values() {
        assert_eq!(f16_to_f32(0x3c00), 1.0);
        assert_eq!(f16_to_f32(0xc000), -2.0);
        assert_eq!(f16_to_f32(0x3555), 0.333_251_95);
        assert_eq!(f16_to_f32(0x0001), 5.960_464_5e-8);
        assert_eq!(f16_to_f32(0x7c00), f32::INFINITY);
        assert_eq!(f16_to_f32(0x0000), 0.0);
    }

    #[test]
    fn same_padding_follows_tflite() {
        // 5 wide, 3×3 kernel, stride 2: 3 outputs, total padding 2, one before.
        let w = Window::new((5, 5), (3, 3), (2, 2), Padding::Same).unwrap();
        assert_eq!((w.oh, w.pad_top), (3, 1));
        // 4 wide, 2×2 stride 2: no padding.
        let w = Window::new((4, 4), (2, 2), (2, 2), Padding::Same).unwrap();
        assert_eq!((w.oh, w.pad_top), (2, 0));
        // 4 wide, 3×3 stride 2: total 1, the odd one after.
        let w = Window::new((4, 4), (3, 3), (2, 2), Padding::Same).unwrap();
        assert_eq!((w.oh, w.pad_top), (2, 0));
    }

    #[test]
    fn convolution_matches_a_direct_sum() {
        // 4×5×2 input, 3×3 kernel, 3 outputs, stride 1 SAME.
        let (ih, iw, ic, co) = (4, 5, 2, 3);
        let x: Vec<f32> = (0..ih * iw * ic).map(|i| (i as f32 * 0.37).sin()).collect();
        let f: Vec<f32> = (0..co * 9 * ic).map(|i| (i as f32 * 0.91).cos()).collect();
        let win = Window::new((ih, iw), (3, 3), (1, 1), Padding::Same).unwrap();
        let y = conv(&x, (ih, iw, ic), &f, co, &win);
        for oy in 0..ih {
            for ox in 0..iw {
                for o in 0..co {
                    let mut s = 0f32;
                    for ky in 0..3 {
                        for kx in 0..3 {
                            let (sy, sx) = (oy as i64 + ky - 1, ox as i64 + kx - 1);
                            if sy < 0 || sx < 0 || sy >= ih as i64 || sx >= iw as i64 {
                                continue;
                            }
                            for c in 0..ic {
                                let xi = ((sy as usize * iw + sx as usize) * ic) + c;
                                let fi = ((o * 3 + ky as usize) * 3 + kx as usize) * ic + c;
                                s += x[xi] * f[fi];
                            }
                        }
                    }
                    let got = y[(oy * iw + ox) * co + o];
                    assert!((got - s).abs() < 1e-4, "({oy},{ox},{o}): {got} vs {s}");
                }
            }
        }
    }

    #[test]
    fn depthwise_matches_a_direct_sum_with_padding_and_stride() {
        for (stride, padding) in [(1, Padding::Same), (2, Padding::Same), (2, Padding::Valid)] {
            let (ih, iw, c) = (7, 6, 3);
            let x: Vec<f32> = (0..ih * iw * c).map(|i| (i as f32 * 0.53).sin()).collect();
            let f: Vec<f32> = (0..9 * c).map(|i| (i as f32 * 0.29).cos()).collect();
            let win = Window::new((ih, iw), (3, 3), (stride, stride), padding).unwrap();
            let y = depthwise_conv(&x, (ih, iw, c), &f, &win);
            for oy in 0..win.oh {
                for ox in 0..win.ow {
                    for ch in 0..c {
                        let mut s = 0f32;
                        for ky in 0..3 {
                            for kx in 0..3 {
                                let sy = (oy * stride + ky) as i64 - win.pad_top as i64;
                                let sx = (ox * stride + kx) as i64 - win.pad_left as i64;
                                if sy < 0 || sx < 0 || sy >= ih as i64 || sx >= iw as i64 {
                                    continue;
                                }
                                let xi = (sy as usize * iw + sx as usize) * c + ch;
                                s += x[xi] * f[(ky * 3 + kx) * c + ch];
                            }
                        }
                        let got = y[(oy * win.ow + ox) * c + ch];
                        assert!((got - s).abs() < 1e-5, "{stride} {padding:?}: {got} vs {s}");
                    }
                }
            }
        }
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        assert!(Graph::from_bytes(&[]).is_err());
        assert!(Graph::from_bytes(b"not a model at all, just text").is_err());
        let model = include_bytes!("../../../assets/mediapipe/face_landmark.tflite");
        for cut in [8, 1000, model.len() / 2] {
            assert!(Graph::from_bytes(&model[..cut]).is_err(), "cut at {cut}");
        }
    }
}

#[cfg(test)]
mod reference {
    use super::*;

    /// The input `tools/facemesh_reference.py` feeds TFLite's own interpreter.
    fn pattern(n: usize, lo: f64, hi: f64) -> Vec<f32> {
        (0..n)
            .map(|i| {
                let i = i as f64;
                (lo + (hi - lo) * (0.5 + 0.5 * (i * 0.0137).sin() * (i * 0.00071).cos())) as f32
            })
            .collect()
    }

    fn sums(v: &[f32]) -> (f64, f64) {
        (
            v.iter().map(|&x| f64::from(x)).sum(),
            v.iter().map(|&x| f64::from(x).abs()).sum(),
        )
    }

    /// Sums and first values of TFLite 2.14's outputs (tflite_runtime, XNNPACK) on the
    /// same input: the interpreter computes what TFLite computes, to float rounding.
    #[test]
    fn outputs_match_tflite_runtime() {
        let det = Graph::from_bytes(include_bytes!(
            "../../../assets/mediapipe/face_detection_short_range.tflite"
        ))
        .unwrap();
        let out = det.run(pattern(128 * 128 * 3, -1.0, 1.0)).unwrap();
        let (s, a) = sums(&out[0]);
        assert!(
            (s - 52290.703).abs() < 0.5 && (a - 199765.39).abs() < 2.0,
            "{s} {a}"
        );
        assert!((out[0][2] - 29.073557).abs() < 1e-3, "{}", out[0][2]);
        let (s, _) = sums(&out[1]);
        assert!((s + 3104.7303).abs() < 0.05, "{s}");
        assert!((out[1][0] + 4.788548).abs() < 1e-3);

        let mesh = Graph::from_bytes(include_bytes!(
            "../../../assets/mediapipe/face_landmark.tflite"
        ))
        .unwrap();
        let out = mesh.run(pattern(192 * 192 * 3, 0.0, 1.0)).unwrap();
        let (s, a) = sums(&out[0]);
        assert!(
            (s - 92063.04).abs() < 1.0 && (a - 95611.78).abs() < 1.0,
            "{s} {a}"
        );
        for (got, want) in out[0]
            .iter()
            .zip([99.74323, 118.63054, -9.169433, 103.7818])
        {
            assert!((got - want).abs() < 2e-3, "{got} vs {want}");
        }
        assert!((out[1][0] + 5.893697).abs() < 1e-3, "{}", out[1][0]);
    }
}
