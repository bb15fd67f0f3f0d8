//! `mouthsync study report`: the paper's Table III (counts of each naturalness score and the
//! mean opinion score per condition, here with a 95 % interval), the correct identification
//! rate of eq. 14 per rater and condition (Fig. 9's box plot) and the share of each
//! condition's clips judged real.
//!
//! Eq. 14: CIR = (clips of the condition identified correctly) / (clips of the condition
//! judged), per rater; "correct" is "real" for the Ori condition and "synthesised" for every
//! model's.

use super::db::Answer;
use super::{Manifest, Result, StudyError, ORIGINAL};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

/// One condition's row of Table III.
#[derive(Debug, Clone, PartialEq)]
pub struct ScoreRow {
    pub condition: String,
    /// Answers scoring 1, 2, 3, 4, 5.
    pub counts: [usize; 5],
    pub n: usize,
    pub mos: Option<f64>,
    /// Half-width of the 95 % interval of the MOS (Student's t; `None` below two answers).
    pub ci95: Option<f64>,
    /// Answers judging the clip a real recording.
    pub judged_real: usize,
}

/// One rater's identification of one condition (eq. 14).
#[derive(Debug, Clone, PartialEq)]
pub struct CirEntry {
    pub rater: String,
    pub condition: String,
    pub correct: usize,
    pub total: usize,
}

impl CirEntry {
    pub fn cir(&self) -> f64 {
        self.correct as f64 / self.total.max(1) as f64
    }
}

/// Everything the report shows.
#[derive(Debug, Clone)]
pub struct Summary {
    pub rows: Vec<ScoreRow>,
    pub cir: Vec<CirEntry>,
    pub raters: usize,
    pub answers: usize,
}

impl Summary {
    /// Tallies `answers` by the manifest's conditions. An answer to a clip the manifest does
    /// not list means the database belongs to another study, and is an error.
    pub fn compute(manifest: &Manifest, answers: &[Answer]) -> Result<Self> {
        let mut rows: Vec<ScoreRow> = manifest
            .conditions
            .iter()
            .map(|c| ScoreRow {
                condition: c.clone(),
                counts: [0; 5],
                n: 0,
                mos: None,
                ci95: None,
                judged_real: 0,
            })
            .collect();
        let mut cir: BTreeMap<(String, usize), (usize, usize)> = BTreeMap::new();
        let mut raters = BTreeSet::new();
        for a in answers {
            let clip = manifest.clip(&a.clip).ok_or_else(|| {
                StudyError::Invalid(format!(
                    "the database has an answer to clip `{}`, which this study does not have: \
is it this study's database?",
                    a.clip
                ))
            })?;
            let ci = manifest
                .conditions
                .iter()
                .position(|c| *c == clip.condition)
                .ok_or_else(|| {
                    StudyError::Invalid(format!("unknown condition {}", clip.condition))
                })?;
            if !(1..=5).contains(&a.score) {
                return Err(StudyError::Invalid(format!(
                    "score {} of rater {} is not 1–5",
                    a.score, a.rater
                )));
            }
            let row = &mut rows[ci];
            row.counts[a.score as usize - 1] += 1;
            row.n += 1;
            row.judged_real += a.judged_real as usize;
            let correct = a.judged_real == (clip.condition == ORIGINAL);
            let e = cir.entry((a.rater.clone(), ci)).or_default();
            e.0 += correct as usize;
            e.1 += 1;
            raters.insert(a.rater.clone());
        }
        for row in &mut rows {
            let scores: Vec<f64> = (0..5)
                .flat_map(|s| std::iter::repeat_n(s as f64 + 1.0, row.counts[s]))
                .collect();
            (row.mos, row.ci95) = mean_ci95(&scores);
        }
        let mut cir: Vec<CirEntry> = cir
            .into_iter()
            .map(|((rater, ci), (correct, total))| CirEntry {
                rater,
                condition: manifest.conditions[ci].clone(),
                correct,
                total,
            })
            .collect();
        cir.sort_by_key(|e| {
            (
                manifest.conditions.iter().position(|c| *c == e.condition),
                e.rater.clone(),
            )
        });
        Ok(Summary {
            rows,
            cir,
            raters: raters.len(),
            answers: answers.len(),
        })
    }

    /// CIR values of each condition, across raters (the box plot's groups).
    pub fn cir_by_condition(&self) -> Vec<(String, Vec<f64>)> {
        self.rows
            .iter()
            .map(|r| {
                (
                    r.condition.clone(),
                    self.cir
                        .iter()
                        .filter(|e| e.condition == r.condition)
                        .map(CirEntry::cir)
                        .collect(),
                )
            })
            .collect()
    }

    pub fn table3_csv(&self) -> String {
        let mut s = String::from(
            "condition,score1_bad,score2_poor,score3_fair,score4_good,score5_excellent,n,mos,ci95_low,ci95_high,judged_real,judged_real_share\n",
        );
        for r in &self.rows {
            let (lo, hi) = interval(r);
            let cells = score_cells(
                r.condition.clone(),
                r,
                [
                    opt(r.mos, 3),
                    opt(lo, 3),
                    opt(hi, 3),
                    r.judged_real.to_string(),
                    opt(share(r), 3),
                ],
            );
            let _ = writeln!(s, "{}", cells.join(","));
        }
        s
    }

    pub fn cir_csv(&self) -> String {
        let mut s = String::from("rater,condition,correct,total,cir\n");
        for e in &self.cir {
            let _ = writeln!(
                s,
                "{},{},{},{},{:.4}",
                e.rater,
                e.condition,
                e.correct,
                e.total,
                e.cir()
            );
        }
        s
    }

    pub fn to_markdown(&self) -> String {
        let mut s = format!(
            "# Viewer study\n\n{} answers from {} rater{}.\n\n## Table III: naturalness scores\n\n\
| condition | 1 Bad | 2 Poor | 3 Fair | 4 Good | 5 Excellent | n | MOS | 95 % interval |\n\
|---|---|---|---|---|---|---|---|---|\n",
            self.answers,
            self.raters,
            plural(self.raters)
        );
        for r in &self.rows {
            let (lo, hi) = interval(r);
            let cells = score_cells(
                label(&r.condition),
                r,
                [
                    opt(r.mos, 2),
                    match (lo, hi) {
                        (Some(l), Some(h)) => format!("{l:.2}–{h:.2}"),
                        _ => "–".into(),
                    },
                ],
            );
            let _ = writeln!(s, "| {} |", cells.join(" | "));
        }
        s.push_str(
            "\n## Correct identification rate (eq. 14) across raters\n\n\
| condition | raters | mean CIR | median CIR | judged real |\n|---|---|---|---|---|\n",
        );
        for ((c, v), r) in self.cir_by_condition().iter().zip(&self.rows) {
            let mut sorted = v.clone();
            sorted.sort_by(f64::total_cmp);
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} of {} ({}) |",
                label(c),
                v.len(),
                opt(mean(v), 3),
                opt(quantile(&sorted, 0.5), 3),
                r.judged_real,
                r.n,
                share(r).map_or("–".into(), |x| format!("{:.1} %", 100.0 * x))
            );
        }
        s.push_str(
            "\nCIR: the share of a rater's clips of the condition identified correctly (real for \
Ori, synthesised for a model); a synthesised condition's \"judged real\" is the share of its \
clips taken for real recordings. Per rater: `cir.csv`; box plot: `cir_boxplot.png`.\n",
        );
        s
    }

    pub fn to_html(&self) -> String {
        let mut s = format!(
            "<p>{} answers from {} rater{}.</p><h2>Table III</h2><table><tr><th>condition</th>\
<th>1 Bad</th><th>2 Poor</th><th>3 Fair</th><th>4 Good</th><th>5 Excellent</th><th>n</th>\
<th>MOS</th><th>±95 %</th><th>judged real</th></tr>",
            self.answers,
            self.raters,
            plural(self.raters)
        );
        for r in &self.rows {
            let cells = score_cells(
                label(&r.condition),
                r,
                [opt(r.mos, 2), opt(r.ci95, 2), r.judged_real.to_string()],
            );
            let _ = write!(s, "<tr><th>{}</th>", cells[0]);
            for c in &cells[1..] {
                let _ = write!(s, "<td>{c}</td>");
            }
            s.push_str("</tr>");
        }
        s.push_str("</table><h2>CIR (eq. 14)</h2><table><tr><th>condition</th><th>raters</th><th>mean CIR</th></tr>");
        for (c, v) in self.cir_by_condition() {
            let _ = write!(
                s,
                "<tr><th>{}</th><td>{}</td><td>{}</td></tr>",
                label(&c),
                v.len(),
                opt(mean(&v), 3)
            );
        }
        s.push_str("</table>");
        s
    }

    /// Writes `report.md`, `table3.csv`, `cir.csv` and `cir_boxplot.png` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<()> {
        std::fs::create_dir_all(dir).map_err(|e| StudyError::io(dir, e))?;
        mouthsync_lipsync::blob::write_atomic(
            &dir.join("report.md"),
            self.to_markdown().as_bytes(),
        )?;
        mouthsync_lipsync::blob::write_atomic(
            &dir.join("table3.csv"),
            self.table3_csv().as_bytes(),
        )?;
        mouthsync_lipsync::blob::write_atomic(&dir.join("cir.csv"), self.cir_csv().as_bytes())?;
        let groups: Vec<(String, Vec<f64>)> = self
            .cir_by_condition()
            .into_iter()
            .map(|(c, v)| (label(&c), v))
            .collect();
        crate::plot::boxplot_png(
            &groups,
            "Correct identification rate per rater (eq. 14)",
            "CIR",
            &dir.join("cir_boxplot.png"),
        )?;
        Ok(())
    }
}

/// The paper's names: Ori, AVPM, AVTM, AVAM.
/// The cells a row of Table III begins with in every form of the report: the condition (as
/// `condition` names it), the count of each score and the number of answers; then `rest`.
fn score_cells(
    condition: String,
    r: &ScoreRow,
    rest: impl IntoIterator<Item = String>,
) -> Vec<String> {
    let mut cells = vec![condition];
    cells.extend(r.counts.iter().map(usize::to_string));
    cells.push(r.n.to_string());
    cells.extend(rest);
    cells
}

fn label(condition: &str) -> String {
    if condition == ORIGINAL {
        "Ori".into()
    } else {
        condition.to_ascii_uppercase()
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

fn share(r: &ScoreRow) -> Option<f64> {
    (r.n > 0).then(|| r.judged_real as f64 / r.n as f64)
}

fn interval(r: &ScoreRow) -> (Option<f64>, Option<f64>) {
    match (r.mos, r.ci95) {
        (Some(m), Some(h)) => (Some(m - h), Some(m + h)),
        _ => (None, None),
    }
}

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or(String::new(), |v| format!("{v:.digits$}"))
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Linear-interpolation quantile of sorted values.
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let h = q.clamp(0.0, 1.0) * (n - 1) as f64;
    let (i, f) = (h.floor() as usize, h - h.floor());
    Some(sorted[i] + f * (sorted[(i + 1).min(n - 1)] - sorted[i]))
}

/// Mean and the half-width of its 95 % interval, `t(0.975, n−1) · s / √n`.
pub fn mean_ci95(v: &[f64]) -> (Option<f64>, Option<f64>) {
    let Some(m) = mean(v) else {
        return (None, None);
    };
    let n = v.len();
    if n < 2 {
        return (Some(m), None);
    }
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64;
    (Some(m), Some(t975(n - 1) * (var / n as f64).sqrt()))
}

/// Student's t 0.975 quantile: exact table to 30 degrees of freedom, then the Cornish–Fisher
/// expansion (error below 1e-4 there).
pub fn t975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    if (1..=30).contains(&df) {
        return TABLE[df - 1];
    }
    let z = 1.959_964f64;
    let d = df.max(1) as f64;
    z + (z.powi(3) + z) / (4.0 * d)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * d * d)
        + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * d.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interval_of_known_values() {
        let (m, h) = mean_ci95(&[1.0, 2.0, 3.0, 4.0, 5.0]);
        assert!((m.unwrap() - 3.0).abs() < 1e-12);
        // s = √2.5, t(4) = 2.776.
        assert!((h.unwrap() - 2.776 * (2.5f64 / 5.0).sqrt()).abs() < 1e-9);
        assert!((t975(31) - 2.0395).abs() < 1e-3);
        assert!((t975(1000) - 1.9623).abs() < 1e-3);
        assert_eq!(mean_ci95(&[4.0]), (Some(4.0), None));
    }
}
