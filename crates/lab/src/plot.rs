//! PNG plots with plotters; the font ships with mouthsync (DejaVu Sans, licence beside it), so no
//! system fonts are read.

use crate::error::{Error, Result};
use crate::labels::StateSpan;
use mouthsync_lipsync::phones::phone_name;
use plotters::prelude::*;
use std::path::Path;

/// The bundled font as "sans-serif", registered once per process for every plot of the
/// workspace.
pub use mouthsync_avsr::plot::register_font;

fn plot_err<E: std::fmt::Display>(e: E) -> Error {
    Error::invalid(format!("plot: {e}"))
}

/// Waveform (top) and spectrogram (bottom) of an audio file with the phone boundaries of
/// `labels` drawn over both and the phone names written between them.
pub fn alignment_png(audio: &Path, labels: &[StateSpan], title: &str, out: &Path) -> Result<()> {
    register_font();
    let a = mouthsync_audio::load_16k(audio)?;
    let x = &a.samples;
    let n_frames = labels.last().map_or(0, |l| l.end);
    // Spectrogram: 512-point FFT of 25 ms Hamming frames every 10 ms, log magnitude.
    let mut planner = realfft::RealFftPlanner::<f32>::new();
    let fft = planner.plan_fft_forward(512);
    let win: Vec<f32> = (0..400)
        .map(|i| 0.54 - 0.46 * (2.0 * std::f32::consts::PI * i as f32 / 399.0).cos())
        .collect();
    let mut spec: Vec<Vec<f32>> = Vec::with_capacity(n_frames);
    let mut buf = vec![0.0f32; 512];
    let mut out_c = fft.make_output_vec();
    for t in 0..n_frames {
        buf.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..400 {
            buf[i] = x.get(t * 160 + i).copied().unwrap_or(0.0) * win[i];
        }
        fft.process(&mut buf, &mut out_c).map_err(plot_err)?;
        spec.push(out_c.iter().map(|c| (c.norm() + 1e-6).ln()).collect());
    }
    let (lo, hi) = spec
        .iter()
        .flatten()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let lo = lo.max(hi - 10.0);

    atomic_png(out, |path| {
        draw_alignment(path, x, labels, &spec, lo, hi, n_frames, title)
    })
}

#[allow(clippy::too_many_arguments)]
fn draw_alignment(
    out: &Path,
    x: &[f32],
    labels: &[StateSpan],
    spec: &[Vec<f32>],
    lo: f32,
    hi: f32,
    n_frames: usize,
    title: &str,
) -> Result<()> {
    let dur = n_frames as f64 / 100.0;
    let backend = BitMapBackend::new(out, (1400, 700));
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(plot_err)?;
    let (top, bottom) = root.split_vertically(250);

    let amp = x.iter().fold(0.0f32, |m, v| m.max(v.abs())).max(1e-6) as f64;
    let mut wave = ChartBuilder::on(&top)
        .margin(8)
        .x_label_area_size(20)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..dur, -amp..amp)
        .map_err(plot_err)?;
    wave.configure_mesh()
        .disable_mesh()
        .y_desc("amplitude")
        .draw()
        .map_err(plot_err)?;
    let step = (x.len() / 4000).max(1);
    wave.draw_series(LineSeries::new(
        x.iter()
            .enumerate()
            .step_by(step)
            .map(|(i, v)| (i as f64 / 16000.0, *v as f64)),
        BLUE.stroke_width(1),
    ))
    .map_err(plot_err)?;

    let mut sp = ChartBuilder::on(&bottom)
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..dur, 0.0..8000.0)
        .map_err(plot_err)?;
    sp.configure_mesh()
        .disable_mesh()
        .x_desc("time (s)")
        .y_desc("Hz")
        .draw()
        .map_err(plot_err)?;
    let bins = 257;
    sp.draw_series(spec.iter().enumerate().flat_map(|(t, col)| {
        (0..bins / 2).map(move |b2| {
            let b = b2 * 2;
            let v = ((col[b].max(col[b + 1]) - lo) / (hi - lo)).clamp(0.0, 1.0) as f64;
            let g = (255.0 * (1.0 - v)) as u8;
            Rectangle::new(
                [
                    (t as f64 / 100.0, b as f64 * 8000.0 / 256.0),
                    ((t + 1) as f64 / 100.0, (b + 2) as f64 * 8000.0 / 256.0),
                ],
                RGBColor(g, g, g).filled(),
            )
        })
    }))
    .map_err(plot_err)?;

    // Phone boundaries (state 0 starts a phone) and names.
    for l in labels.iter().filter(|l| l.state == 0) {
        let t0 = l.start as f64 / 100.0;
        let end = labels
            .iter()
            .skip_while(|m| m.start < l.start)
            .skip(1)
            .find(|m| m.state == 0)
            .map_or(n_frames, |m| m.start);
        let mid = (l.start + end) as f64 / 200.0;
        for chart_wave in [true, false] {
            let style = RED.stroke_width(1);
            if chart_wave {
                wave.draw_series(LineSeries::new([(t0, -amp), (t0, amp)], style))
                    .map_err(plot_err)?;
            } else {
                sp.draw_series(LineSeries::new([(t0, 0.0), (t0, 8000.0)], style))
                    .map_err(plot_err)?;
            }
        }
        wave.draw_series(std::iter::once(Text::new(
            phone_name(l.phone).to_string(),
            (mid, amp * 0.85),
            ("sans-serif", 14).into_font().color(&RED),
        )))
        .map_err(plot_err)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 90, 200),
    RGBColor(20, 150, 60),
    RGBColor(160, 80, 200),
    RGBColor(230, 140, 20),
    RGBColor(90, 90, 90),
];

/// Writes to a temporary PNG beside `out`, then renames (plotters writes directly).
fn atomic_png(out: &Path, draw: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let tmp = out.with_extension("tmp.png");
    if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
    }
    let r = draw(&tmp);
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
        return r;
    }
    std::fs::rename(&tmp, out).map_err(|e| Error::io(out, e))
}

/// Fig. 5 of the paper: PNME per utterance (top) and per visual parameter (bottom), one line per
/// system.
pub fn pnme_png(systems: &[(&str, &[f64], &[f64])], out: &Path) -> Result<()> {
    register_font();
    atomic_png(out, |path| {
        let root = BitMapBackend::new(path, (1200, 800)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (top, bottom) = root.split_vertically(400);
        for (panel, per_utt) in [(top, true), (bottom, false)] {
            let series: Vec<&[f64]> = systems
                .iter()
                .map(|s| if per_utt { s.1 } else { s.2 })
                .collect();
            let n = series.iter().map(|s| s.len()).max().unwrap_or(1);
            let ymax = series
                .iter()
                .flat_map(|s| s.iter())
                .fold(0.0f64, |m, v| m.max(*v))
                * 1.1;
            let mut chart = ChartBuilder::on(&panel)
                .margin(10)
                .caption(
                    if per_utt {
                        "PNME per test utterance"
                    } else {
                        "PNME per visual parameter"
                    },
                    ("sans-serif", 18),
                )
                .x_label_area_size(35)
                .y_label_area_size(50)
                .build_cartesian_2d(0usize..n.max(2), 0.0..ymax.max(1e-6))
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc(if per_utt { "utterance" } else { "parameter" })
                .y_desc("PNME (%)")
                .draw()
                .map_err(plot_err)?;
            for (i, (s, name)) in series.iter().zip(systems.iter().map(|s| s.0)).enumerate() {
                let c = PALETTE[i % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(
                        s.iter().enumerate().map(|(k, v)| (k + 1, *v)),
                        c.stroke_width(2),
                    ))
                    .map_err(plot_err)?
                    .label(name.to_string())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                    });
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)
    })
}

/// Fig. 6 of the paper: estimated (red) versus actual (black) trajectories of one visual
/// parameter for up to eight utterances. Each entry: (title, actual, estimated) values per frame.
pub fn trajectories_png(items: &[(String, Vec<f32>, Vec<f32>)], out: &Path) -> Result<()> {
    register_font();
    atomic_png(out, |path| {
        let root = BitMapBackend::new(path, (1400, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let panels = root.split_evenly((2, 4));
        for (panel, (title, actual, est)) in panels.iter().zip(items) {
            let (lo, hi) = actual
                .iter()
                .chain(est)
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), v| {
                    (l.min(*v), h.max(*v))
                });
            let pad = ((hi - lo) * 0.1).max(1e-3);
            let mut chart = ChartBuilder::on(panel)
                .margin(6)
                .caption(title, ("sans-serif", 15))
                .x_label_area_size(25)
                .y_label_area_size(40)
                .build_cartesian_2d(
                    0.0..actual.len() as f64 / 100.0,
                    (lo - pad) as f64..(hi + pad) as f64,
                )
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(4)
                .y_labels(4)
                .draw()
                .map_err(plot_err)?;
            chart
                .draw_series(LineSeries::new(
                    actual
                        .iter()
                        .enumerate()
                        .map(|(t, v)| (t as f64 / 100.0, *v as f64)),
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?;
            chart
                .draw_series(LineSeries::new(
                    est.iter()
                        .enumerate()
                        .map(|(t, v)| (t as f64 / 100.0, *v as f64)),
                    RED.stroke_width(2),
                ))
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)
    })
}

/// One utterance's lip sync against the real mouth: the real opening per video frame (black,
/// scaled to 0–1 over the utterance), the estimated opening (red) and the openness of the cue
/// shown (blue steps, with each cue's letter above it).
pub fn cues_png(
    title: &str,
    real: &[f64],
    fps: f64,
    estimated: &[f32],
    cues: &[mouthsync_lipsync::shapes::Cue],
    out: &Path,
) -> Result<()> {
    register_font();
    let dur = cues
        .last()
        .map_or(0.0, |c| c.end)
        .max(real.len() as f64 / fps);
    let (lo, hi) = real
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    let span = (hi - lo).max(1e-6);
    atomic_png(out, |path| {
        let root = BitMapBackend::new(path, (1400, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .caption(title, ("sans-serif", 18))
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..dur, -0.05..1.2)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time (s)")
            .y_desc("opening")
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(LineSeries::new(
                real.iter()
                    .enumerate()
                    .map(|(k, v)| ((k as f64 + 0.5) / fps, (v - lo) / span)),
                BLACK.stroke_width(2),
            ))
            .map_err(plot_err)?
            .label("real mouth (video)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        chart
            .draw_series(LineSeries::new(
                estimated
                    .iter()
                    .enumerate()
                    .map(|(t, v)| (t as f64 / 100.0, f64::from(*v))),
                RED.stroke_width(1),
            ))
            .map_err(plot_err)?
            .label("estimated opening")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        let steps: Vec<(f64, f64)> = cues
            .iter()
            .flat_map(|c| {
                let o = f64::from(c.shape.openness());
                [(c.start, o), (c.end, o)]
            })
            .collect();
        chart
            .draw_series(LineSeries::new(steps, BLUE.stroke_width(2)))
            .map_err(plot_err)?
            .label("cue openness")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(cues.iter().map(|c| {
                Text::new(
                    c.shape.to_string(),
                    (c.start, 1.1),
                    ("sans-serif", 13).into_font().color(&BLUE),
                )
            }))
            .map_err(plot_err)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
        root.present().map_err(plot_err)
    })
}

/// A box plot (median, quartiles, whiskers to the furthest value within 1.5 IQR, every value
/// as a dot) of each group's values on a 0–1 axis, e.g. Fig. 9's correct identification rates.
/// Drawn from rectangles and lines: plotters' own box plot is a feature we would build for one
/// figure.
pub fn boxplot_png(
    groups: &[(String, Vec<f64>)],
    title: &str,
    y_desc: &str,
    out: &Path,
) -> Result<()> {
    register_font();
    let n = groups.len().max(1);
    let names: Vec<String> = groups.iter().map(|g| g.0.clone()).collect();
    atomic_png(out, |path| {
        let root = BitMapBackend::new(path, (200 + 140 * n as u32, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(12)
            .caption(title, ("sans-serif", 18))
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.5f64..n as f64 - 0.5, -0.02f64..1.02)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n + 1)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    names.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .y_desc(y_desc)
            .draw()
            .map_err(plot_err)?;
        for (i, (_, values)) in groups.iter().enumerate() {
            let x = i as f64;
            let mut v: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
            if v.is_empty() {
                continue;
            }
            v.sort_by(f64::total_cmp);
            let q = |p: f64| {
                let h = p * (v.len() - 1) as f64;
                let (k, f) = (h.floor() as usize, h - h.floor());
                v[k] + f * (v[(k + 1).min(v.len() - 1)] - v[k])
            };
            let (q1, med, q3) = (q(0.25), q(0.5), q(0.75));
            let iqr = q3 - q1;
            let lo = v
                .iter()
                .copied()
                .find(|&y| y >= q1 - 1.5 * iqr)
                .unwrap_or(q1);
            let hi = v
                .iter()
                .rev()
                .copied()
                .find(|&y| y <= q3 + 1.5 * iqr)
                .unwrap_or(q3);
            let c = PALETTE[i % PALETTE.len()];
            chart
                .draw_series([Rectangle::new(
                    [(x - 0.3, q1), (x + 0.3, q3)],
                    c.mix(0.25).filled(),
                )])
                .map_err(plot_err)?;
            chart
                .draw_series([
                    PathElement::new(
                        vec![
                            (x - 0.3, q1),
                            (x + 0.3, q1),
                            (x + 0.3, q3),
                            (x - 0.3, q3),
                            (x - 0.3, q1),
                        ],
                        c.stroke_width(2),
                    ),
                    PathElement::new(vec![(x - 0.3, med), (x + 0.3, med)], BLACK.stroke_width(3)),
                    PathElement::new(vec![(x, q3), (x, hi)], c.stroke_width(2)),
                    PathElement::new(vec![(x, q1), (x, lo)], c.stroke_width(2)),
                    PathElement::new(vec![(x - 0.12, hi), (x + 0.12, hi)], c.stroke_width(2)),
                    PathElement::new(vec![(x - 0.12, lo), (x + 0.12, lo)], c.stroke_width(2)),
                ])
                .map_err(plot_err)?;
            chart
                .draw_series(v.iter().map(|&y| Circle::new((x, y), 3, BLACK.filled())))
                .map_err(plot_err)?;
        }
        root.present().map_err(plot_err)
    })
}
