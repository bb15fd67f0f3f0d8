//! Word error scoring exactly as HTK's `HResults` does it.
//!
//! Reference and hypothesis are aligned by dynamic programming with HResults' integer
//! penalties (substitution 10, deletion 7, insertion 7). As in HResults (`DoCompare`), every
//! grid cell carries the hit/substitution/deletion/insertion counts of the path that reached it
//! (no separate backtrace), and a cell is filled with this preference order:
//!
//! 1. the diagonal (hit or substitution) if its score is `<=` both others,
//! 2. otherwise the insertion if its score is strictly below the deletion's,
//! 3. otherwise the deletion.
//!
//! With `N` reference words, `H` hits, `S` substitutions, `D` deletions and `I` insertions
//! (summed over all utterances):
//! `%Corr = H / N = (N − D − S) / N`, `Acc = (N − D − S − I) / N`, `WER = (S + D + I) / N`.

use serde::{Deserialize, Serialize};

/// HResults' substitution penalty.
pub const SUB_PENALTY: u32 = 10;
/// HResults' deletion penalty.
pub const DEL_PENALTY: u32 = 7;
/// HResults' insertion penalty.
pub const INS_PENALTY: u32 = 7;

/// Alignment counts of one or many utterances.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ScoreCounts {
    /// Reference words `N`.
    pub n: usize,
    /// Hits `H`.
    pub hits: usize,
    /// Substitutions `S`.
    pub subs: usize,
    /// Deletions `D`.
    pub dels: usize,
    /// Insertions `I`.
    pub ins: usize,
    /// Utterances scored.
    pub sentences: usize,
    /// Utterances with at least one error (HResults' sentence errors).
    pub sentence_errors: usize,
}

#[derive(Clone, Copy, Default)]
struct Cell {
    score: u32,
    hits: usize,
    subs: usize,
    dels: usize,
    ins: usize,
}

/// Aligns `hypothesis` against `reference` (any comparable word type) and returns the counts.
pub fn align<T: PartialEq>(reference: &[T], hypothesis: &[T]) -> ScoreCounts {
    let (nr, nt) = (reference.len(), hypothesis.len());
    // prev = row i-1 (hypothesis index), cur = row i; column j = reference index.
    let mut prev: Vec<Cell> = Vec::with_capacity(nr + 1);
    let mut c = Cell::default();
    prev.push(c);
    for _ in 0..nr {
        c.score += DEL_PENALTY;
        c.dels += 1;
        prev.push(c);
    }
    let mut cur = prev.clone();
    for i in 1..=nt {
        cur[0] = prev[0];
        cur[0].score += INS_PENALTY;
        cur[0].ins += 1;
        for j in 1..=nr {
            let same = reference[j - 1] == hypothesis[i - 1];
            let h = prev[j].score + INS_PENALTY;
            let d = prev[j - 1].score + if same { 0 } else { SUB_PENALTY };
            let v = cur[j - 1].score + DEL_PENALTY;
            cur[j] = if d <= h && d <= v {
                let mut x = prev[j - 1];
                x.score = d;
                if same {
                    x.hits += 1;
                } else {
                    x.subs += 1;
                }
                x
            } else if h < v {
                let mut x = prev[j];
                x.score = h;
                x.ins += 1;
                x
            } else {
                let mut x = cur[j - 1];
                x.score = v;
                x.dels += 1;
                x
            };
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    let last = prev[nr];
    let errors = last.subs + last.dels + last.ins;
    ScoreCounts {
        n: nr,
        hits: last.hits,
        subs: last.subs,
        dels: last.dels,
        ins: last.ins,
        sentences: 1,
        sentence_errors: usize::from(errors > 0),
    }
}

impl ScoreCounts {
    /// Adds the counts of another utterance or set.
    pub fn add(&mut self, other: &ScoreCounts) {
        self.n += other.n;
        self.hits += other.hits;
        self.subs += other.subs;
        self.dels += other.dels;
        self.ins += other.ins;
        self.sentences += other.sentences;
        self.sentence_errors += other.sentence_errors;
    }

    /// Sum of many counts.
    pub fn sum<'a>(items: impl IntoIterator<Item = &'a ScoreCounts>) -> ScoreCounts {
        let mut t = ScoreCounts::default();
        for c in items {
            t.add(c);
        }
        t
    }

    /// Word errors `S + D + I`.
    pub fn errors(&self) -> usize {
        self.subs + self.dels + self.ins
    }

    /// `WER = (S + D + I) / N` in percent (`None` without reference words).
    pub fn wer(&self) -> Option<f64> {
        (self.n > 0).then(|| 100.0 * self.errors() as f64 / self.n as f64)
    }

    /// HResults' `%Corr = (N − D − S) / N` in percent.
    pub fn percent_correct(&self) -> Option<f64> {
        (self.n > 0).then(|| 100.0 * (self.n - self.dels - self.subs) as f64 / self.n as f64)
    }

    /// HResults' `Acc = (N − D − S − I) / N` in percent (may be negative).
    pub fn accuracy(&self) -> Option<f64> {
        (self.n > 0).then(|| {
            100.0 * (self.n as f64 - (self.dels + self.subs + self.ins) as f64) / self.n as f64
        })
    }

    /// HResults' `WORD:` line, e.g. `WORD: %Corr=83.33, Acc=66.67 [H=5, D=0, S=1, I=1, N=6]`.
    pub fn hresults_line(&self) -> String {
        format!(
            "WORD: %Corr={:.2}, Acc={:.2} [H={}, D={}, S={}, I={}, N={}]",
            self.percent_correct().unwrap_or(0.0),
            self.accuracy().unwrap_or(0.0),
            self.hits,
            self.dels,
            self.subs,
            self.ins,
            self.n
        )
    }
}
