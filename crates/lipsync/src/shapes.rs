//! Mouth shapes (Rhubarb Lip Sync's nine: A–F basic, G, H, X extended), the per-frame shape
//! decision from the AVAM's articulator posteriors and the estimated mouth opening, and timed
//! cues with a minimum hold.
//!
//! The decision is articulatory first, then by opening: a frame is rest (X) when the model puts
//! it in silence; closed (A) when the lips are shut (manner = closure with the teeth hidden:
//! M, B, P); F/V (G) when the upper teeth meet the lower lip (a fricative with the teeth showing
//! and no tongue visible, i.e. F, V — or HH, whose articulators are the same, so the phone
//! posterior separates them); L (H) for a sonorant with the tongue on the ridge; rounded lips give
//! puckered (F) or, with the mouth open, slightly rounded (E); everything else is B, C or D by the
//! estimated opening. Because the articulators come from the DBN and the opening from the
//! inverted visual parameters, a phone that the recogniser gets wrong but articulates alike still
//! gets the right mouth.
//!
//! When the phones are known (given timings, aligned dialog text, a recogniser's labels) the
//! label decides what it is sure of — where the lips close, touch the teeth or rest — and the
//! AVAM, clamped to the labels, still grades the rounding and the opening
//! ([`ShapeEvidence::label`]): a labelled M, B or P is closed (A) however open the audio-to-visual
//! estimate makes it, and kept through the minimum hold ([`cues_holding`]); no other label is
//! ever A; F, V are G; L is H when open enough; rounded phones are F or E by the opening; an open
//! vowel is never shown closer than C. The estimate was learned on one speaker's face, the labels
//! hold for any speaker, so where both speak the label wins.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One of Rhubarb Lip Sync's mouth shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Shape {
    /// Closed mouth, slight pressure: M, B, P.
    A,
    /// Slightly open, clenched teeth: most consonants, EE.
    B,
    /// Open: EH, AE.
    C,
    /// Wide open: AA.
    D,
    /// Slightly rounded: AO, ER.
    E,
    /// Puckered: UW, OW, W.
    F,
    /// Upper teeth on the lower lip: F, V (extended).
    G,
    /// Tongue raised behind the upper teeth: long L (extended).
    H,
    /// Idle, lips closed and relaxed: pauses (extended).
    X,
}

impl Shape {
    /// All shapes in Rhubarb's order.
    pub const ALL: [Shape; 9] = [
        Shape::A,
        Shape::B,
        Shape::C,
        Shape::D,
        Shape::E,
        Shape::F,
        Shape::G,
        Shape::H,
        Shape::X,
    ];

    /// The letter.
    pub fn letter(self) -> char {
        match self {
            Shape::A => 'A',
            Shape::B => 'B',
            Shape::C => 'C',
            Shape::D => 'D',
            Shape::E => 'E',
            Shape::F => 'F',
            Shape::G => 'G',
            Shape::H => 'H',
            Shape::X => 'X',
        }
    }

    /// Parses a letter (either case).
    pub fn from_letter(c: char) -> Option<Shape> {
        Shape::ALL
            .into_iter()
            .find(|s| s.letter() == c.to_ascii_uppercase())
    }

    /// The basic shape an extended one falls back to when it is not drawn (as Rhubarb: G → B,
    /// H → C, X → A).
    pub fn basic(self) -> Shape {
        match self {
            Shape::G => Shape::B,
            Shape::H => Shape::C,
            Shape::X => Shape::A,
            s => s,
        }
    }

    /// True for A–F.
    pub fn is_basic(self) -> bool {
        self.basic() == self
    }

    /// Preston Blair name (Moho / OpenToonz switch layers).
    pub fn preston_blair(self) -> &'static str {
        match self {
            Shape::A => "MBP",
            Shape::B => "etc",
            Shape::C => "E",
            Shape::D => "AI",
            Shape::E => "O",
            Shape::F => "U",
            Shape::G => "FV",
            Shape::H => "L",
            Shape::X => "rest",
        }
    }

    /// How open the mouth of this shape is, 0 (closed) – 1 (wide open), from Rhubarb's
    /// descriptions: B "slightly open", C "open", D "wide open", E "not wider open than C",
    /// F puckered (a small opening), G teeth on lip, H "at least as open as C, not quite D".
    /// This is the per-frame openness of a cue track used in the evaluation and in `tracks`.
    pub fn openness(self) -> f32 {
        match self {
            Shape::A | Shape::X => 0.0,
            Shape::B => 0.25,
            Shape::C => 0.6,
            Shape::D => 1.0,
            Shape::E => 0.45,
            Shape::F => 0.25,
            Shape::G => 0.15,
            Shape::H => 0.7,
        }
    }
}

impl fmt::Display for Shape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.letter())
    }
}

/// Which extended shapes (G, H, X) the character has; A–F are always there.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShapeSet {
    pub g: bool,
    pub h: bool,
    pub x: bool,
}

impl Default for ShapeSet {
    /// All three, as Rhubarb's default `GHX`.
    fn default() -> Self {
        ShapeSet {
            g: true,
            h: true,
            x: true,
        }
    }
}

impl ShapeSet {
    /// Parses Rhubarb's `--extendedShapes` string: any of `G`, `H`, `X` (e.g. `"GX"`, `""`).
    pub fn parse(s: &str) -> Result<Self> {
        let mut set = ShapeSet {
            g: false,
            h: false,
            x: false,
        };
        for c in s.chars().filter(|c| !c.is_whitespace() && *c != ',') {
            match c.to_ascii_uppercase() {
                'G' => set.g = true,
                'H' => set.h = true,
                'X' => set.x = true,
                other => {
                    return Err(Error::Invalid(format!(
                        "extended shapes: `{other}` is not one of G, H, X"
                    )))
                }
            }
        }
        Ok(set)
    }

    /// True if the shape can be used.
    pub fn contains(&self, s: Shape) -> bool {
        match s {
            Shape::G => self.g,
            Shape::H => self.h,
            Shape::X => self.x,
            _ => true,
        }
    }

    /// The shape, or its basic fallback if it is not in the set.
    pub fn map(&self, s: Shape) -> Shape {
        if self.contains(s) {
            s
        } else {
            s.basic()
        }
    }

    /// The closed resting mouth of this set (X, or A without X).
    pub fn rest(&self) -> Shape {
        self.map(Shape::X)
    }
}

/// What a known phone label says about the mouth: the classes whose shape the label decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PhoneClass {
    /// `sil`, `sp`: the rest shape (or, with [`ShapeRules::breaths`], the breath).
    Silence,
    /// M, B, P: the lips close.
    Bilabial,
    /// F, V: the upper teeth on the lower lip.
    Labiodental,
    /// L: the tongue on the ridge.
    Lateral,
    /// W, UW, OW, OY, UH: rounded lips.
    Rounded,
    /// AA, AE, AH, AO, AW, AY: the mouth open.
    OpenVowel,
    /// Every other phone: shaped by the articulators and the opening, the lips never shut.
    Other,
}

impl PhoneClass {
    /// The class of a phone (its id in the phone table).
    pub fn of(phone: usize) -> PhoneClass {
        match crate::phones::phone_name(phone) {
            "sil" | "sp" => PhoneClass::Silence,
            "M" | "B" | "P" => PhoneClass::Bilabial,
            "F" | "V" => PhoneClass::Labiodental,
            "L" => PhoneClass::Lateral,
            "W" | "UW" | "OW" | "OY" | "UH" => PhoneClass::Rounded,
            "AA" | "AE" | "AH" | "AO" | "AW" | "AY" => PhoneClass::OpenVowel,
            _ => PhoneClass::Other,
        }
    }
}

/// A frame's known phone: its class, and how open phonetics says the jaw is for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Label {
    pub class: PhoneClass,
    /// The phone's jaw opening, 0 (closed) – 1 (wide open): [`jaw_opening`]; `None` where
    /// the estimate is trusted on its own (the voice is the one the models learnt: on GRID
    /// s1's own real mouth the jaw lowered the cues' r, see docs/results.md).
    pub jaw: Option<f32>,
}

impl Label {
    /// The label of a phone (its id in the phone table).
    pub fn of(phone: usize) -> Label {
        Label {
            class: PhoneClass::of(phone),
            jaw: Some(jaw_opening(phone)),
        }
    }
}

/// How open the jaw is for a phone, 0 (closed) – 1 (wide open), by the phone's place on the
/// vowel chart of General American: the low vowels (`AA AE`, and `AY AW`, which start
/// there) widest, then the low-mid (`AO AH`), the mid (`EH EY OY OW ER`) and the high ones
/// (`IH UH IY UW`); consonants nearly closed, the lips on the teeth (`F V`) or rounded
/// narrow (`W`) nearly shut, `HH` (the vowel's mouth ahead of it) and `L` half open, the
/// lips shut for `M B P` and silence.
pub fn jaw_opening(phone: usize) -> f32 {
    match crate::phones::phone_name(phone) {
        "AA" | "AE" | "AY" | "AW" => 1.0,
        "AO" => 0.7,
        "AH" => 0.65,
        "EH" => 0.6,
        "EY" | "OY" => 0.55,
        "OW" => 0.5,
        "ER" => 0.45,
        "IH" => 0.4,
        "UH" => 0.35,
        "IY" => 0.3,
        "UW" => 0.25,
        "HH" | "L" => 0.5,
        "F" | "V" | "W" => 0.15,
        "M" | "B" | "P" | "sil" | "sp" => 0.0,
        _ => 0.25,
    }
}

/// What the shape decision looks at in one 100 Hz frame (all probabilities in 0–1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShapeEvidence {
    /// P(silence or short pause).
    pub silence: f32,
    /// P(lips shut): manner = closure and teeth hidden (M, B, P).
    pub lips_closed: f32,
    /// P(labiodental): fricative, teeth showing, no tongue visible, not HH.
    pub labiodental: f32,
    /// P(lateral): sonorant with the tongue on the alveolar ridge (L).
    pub lateral: f32,
    /// P(lipRounding = rounded).
    pub rounded: f32,
    /// P(lipRounding = slight).
    pub slightly_rounded: f32,
    /// Estimated mouth opening, 0 (closed) – 1 (wide open).
    pub opening: f32,
    /// The silence is explicit: a silence label of given phone timings, or audio at the
    /// recording's noise floor. Such a frame shows the rest shape unless
    /// [`ShapeRules::breaths`] asks for the inhale.
    pub hushed: bool,
    /// The frame's known phone (given timings, aligned dialog text or a recogniser's
    /// labels), `None` when the phones are not known. Where its class is decisive (closed
    /// lips, teeth on the lip, the tongue, silence, an open vowel) the shape follows the label
    /// rather than the audio-to-visual estimate, which was learned on one speaker's face; its
    /// jaw opening is weighed with the estimate ([`ShapeRules::phone_jaw`]).
    pub label: Option<Label>,
}

/// Settings of the shape decision and the cue timing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShapeRules {
    /// Opening (0–1) below which an unrounded speech frame is closed-ish (B rather than C).
    pub open_c: f32,
    /// Opening above which it is wide open (D).
    pub open_d: f32,
    /// Opening above which rounded lips are E (open, rounded) rather than F (puckered).
    pub rounded_open: f32,
    /// Opening below which any speech frame reads as closed lips (A): the visual estimate says
    /// the lips are shut even if the articulators are unsure. Only when the phones are not
    /// known: a label says where the lips close ([`ShapeEvidence::label`]).
    pub closed_below: f32,
    /// Opening below which a silent frame is the idle mouth (X); above it the mouth is
    /// already moving towards the next sound (or still from the last: coarticulation reaches
    /// into pauses) and the frame is shaped by its opening.
    pub rest_below: f32,
    /// Posterior above which an articulatory class decides the shape.
    pub decide: f32,
    /// Opening above which the articulators' "lips shut" is not believed: the visual estimate
    /// (the better-measured of the two) contradicts a closure there. Only when the phones are
    /// not known: a labelled bilabial is closed whatever the estimate.
    pub closure_gate: f32,
    /// Shortest cue (seconds); shorter ones are merged into a neighbour, except the closure of
    /// a labelled bilabial, which is widened to it ([`cues_holding`]).
    pub min_hold: f64,
    /// Shape explicit silence by the estimated opening too (the inhale before a phrase);
    /// without it explicit silence is the rest shape.
    #[serde(default)]
    pub breaths: bool,
    /// In a frame whose phone is known, the weight (0–1) of the phone's jaw opening
    /// ([`Label::jaw`]) against the estimated opening: the estimate is one speaker's
    /// audio-to-visual map, and on another voice it is compressed and blurred, while the
    /// phone says how high the vowel is.
    #[serde(default = "default_phone_jaw")]
    pub phone_jaw: f32,
}

fn default_phone_jaw() -> f32 {
    ShapeRules::default().phone_jaw
}

impl Default for ShapeRules {
    fn default() -> Self {
        // Tuned on 135 training utterances of GRID s1 (never the dev split) with
        // `cargo run --release --example tune_cues`, for the bundled AVAM: the estimated
        // opening is a posterior mean, compressed towards the middle, so its thresholds sit
        // below the shapes' nominal openness; the articulators decide only when nearly sure.
        ShapeRules {
            open_c: 0.45,
            open_d: 0.75,
            rounded_open: 0.45,
            closed_below: 0.2,
            rest_below: 0.25,
            decide: 0.98,
            closure_gate: 0.25,
            min_hold: 0.04,
            breaths: false,
            // Chosen on dr1 and dr2 of timit-dev (`bench-timit`; dr3 and dr4 not looked at).
            phone_jaw: 0.6,
        }
    }
}

impl ShapeRules {
    /// Checks the settings.
    pub fn validate(&self) -> Result<()> {
        let unit = |x: f32| x.is_finite() && (0.0..=1.0).contains(&x);
        if !(unit(self.open_c)
            && unit(self.open_d)
            && unit(self.rounded_open)
            && unit(self.closed_below)
            && unit(self.rest_below)
            && unit(self.decide)
            && unit(self.closure_gate)
            && self.open_c <= self.open_d)
        {
            return Err(Error::Invalid(
                "shape thresholds must lie in 0–1 with open_c <= open_d".into(),
            ));
        }
        if !unit(self.phone_jaw) {
            return Err(Error::Invalid(format!(
                "the phones' jaw weight must lie in 0–1, not {}",
                self.phone_jaw
            )));
        }
        if !(self.min_hold.is_finite() && (0.0..=1.0).contains(&self.min_hold)) {
            return Err(Error::Invalid(
                "minimum hold must be between 0 and 1000 ms".into(),
            ));
        }
        Ok(())
    }

    /// The shape of one frame (before the shape set is applied): by its label's class when the
    /// phones are known, otherwise by the articulators and the opening alone.
    pub fn decide(&self, e: &ShapeEvidence) -> Shape {
        if let Some(label) = e.label {
            return self.decide_labelled(e, label);
        }
        let p = self.decide;
        if e.silence > p && (e.opening < self.rest_below || (e.hushed && !self.breaths)) {
            return Shape::X;
        }
        if e.silence > p {
            return if e.opening < self.open_c {
                Shape::B
            } else {
                Shape::C
            };
        }
        if (e.lips_closed > p && e.opening < self.closure_gate) || e.opening < self.closed_below {
            return Shape::A;
        }
        if e.labiodental > p {
            return Shape::G;
        }
        // H: "the mouth at least as open as C" (Rhubarb); a closed-looking L is B.
        if e.lateral > p && e.opening >= self.open_c {
            return Shape::H;
        }
        self.by_rounding_and_opening(e)
    }

    /// The shape of a frame whose phone is known: the label decides closure, teeth on the lip,
    /// the tongue and rest; the articulators and the opening grade the rest. Only a labelled
    /// bilabial is closed (A) — however open the estimate, which was learned on one face and
    /// misses short or another speaker's closures — only labelled silence rests (X), and an
    /// open vowel is at least C (the estimate may be compressed for another speaker's open
    /// vowel). In speech the opening is the estimate's weighed with the phone's jaw.
    fn decide_labelled(&self, e: &ShapeEvidence, label: Label) -> Shape {
        let p = self.decide;
        // Speech frames grade by the opening weighed with the phone's jaw; a pause by the
        // estimate alone (the mouth's way into and out of it).
        let speech = ShapeEvidence {
            opening: match label.jaw {
                Some(jaw) => (1.0 - self.phone_jaw) * e.opening + self.phone_jaw * jaw,
                None => e.opening,
            },
            ..*e
        };
        match label.class {
            // Explicit silence (given timings, the noise floor) rests; an aligned pause that
            // the mouth is already opening out of (or not yet closed after) is shaped by the
            // opening, as without labels: coarticulation reaches into pauses.
            PhoneClass::Silence => {
                if e.opening < self.rest_below || (e.hushed && !self.breaths) {
                    Shape::X
                } else if e.opening < self.open_c {
                    Shape::B
                } else {
                    Shape::C
                }
            }
            PhoneClass::Bilabial => Shape::A,
            PhoneClass::Labiodental => Shape::G,
            PhoneClass::Lateral if speech.opening >= self.open_c => Shape::H,
            PhoneClass::Rounded => self.rounded(&speech),
            PhoneClass::OpenVowel => {
                if e.rounded > p || e.slightly_rounded > p {
                    Shape::E
                } else if speech.opening < self.open_d {
                    Shape::C
                } else {
                    Shape::D
                }
            }
            PhoneClass::Lateral | PhoneClass::Other => self.by_rounding_and_opening(&speech),
        }
    }

    /// Rounded lips: open (E) or puckered (F) by the opening.
    fn rounded(&self, e: &ShapeEvidence) -> Shape {
        if e.opening > self.rounded_open {
            Shape::E
        } else {
            Shape::F
        }
    }

    /// Rounded or slightly rounded lips by the articulators, otherwise B, C or D by the opening.
    fn by_rounding_and_opening(&self, e: &ShapeEvidence) -> Shape {
        let p = self.decide;
        if e.rounded > p {
            return self.rounded(e);
        }
        if e.slightly_rounded > p && e.opening <= self.open_d {
            return Shape::E;
        }
        if e.opening < self.open_c {
            Shape::B
        } else if e.opening < self.open_d {
            Shape::C
        } else {
            Shape::D
        }
    }
}

/// A mouth shape over a time span (seconds; `end` is the next cue's `start`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cue {
    pub start: f64,
    pub end: f64,
    pub shape: Shape,
}

/// Timed cues from per-frame shapes at `frame_rate` Hz, covering `[0, duration)`: the shape
/// set applied, runs joined, cues shorter than `min_hold` merged into the neighbour whose shape
/// is closest in openness (a flicker of one frame is absorbed, a real closure kept when it is
/// long enough). Times are on the 10 ms grid, as Rhubarb's.
///
/// ```
/// use mouthsync_lipsync::shapes::{cues_from_frames, Shape, ShapeSet};
/// use Shape::*;
/// let frames = [X, X, X, X, A, A, A, A, A, D, C, C, C, C, C, C, X, X, X, X];
/// let cues = cues_from_frames(&frames, 100.0, 0.2, &ShapeSet::default(), 0.04);
/// let shapes: Vec<Shape> = cues.iter().map(|c| c.shape).collect();
/// assert_eq!(shapes, [X, A, C, X]); // the one-frame D is absorbed by the C next to it
/// assert_eq!((cues[1].start, cues[1].end), (0.04, 0.09));
/// ```
pub fn cues_from_frames(
    shapes: &[Shape],
    frame_rate: f64,
    duration: f64,
    set: &ShapeSet,
    min_hold: f64,
) -> Vec<Cue> {
    cues_holding(shapes, &[], frame_rate, duration, set, min_hold)
}

/// [`cues_from_frames`], with the runs that contain a `held` frame kept: a held run shorter
/// than `min_hold` is widened to it into its neighbours (half each side where they allow)
/// instead of being merged away, and a short run beside it goes to its other neighbour when it
/// can. This is how a labelled bilabial stays closed for a visible cue however short its
/// closure: the label says the lips shut, and a minimum hold that dropped it would lose the
/// most visible event of speech. `held` may be shorter than `shapes` (missing frames are not
/// held).
///
/// ```
/// use mouthsync_lipsync::shapes::{cues_holding, Shape, ShapeSet};
/// use Shape::*;
/// let frames = [X, X, X, X, C, C, C, C, C, A, A, C, C, C, C, C, X, X, X, X];
/// let mut held = [false; 20];
/// held[9..11].fill(true);
/// let cues = cues_holding(&frames, &held, 100.0, 0.2, &ShapeSet::default(), 0.04);
/// let shapes: Vec<Shape> = cues.iter().map(|c| c.shape).collect();
/// assert_eq!(shapes, [X, C, A, C, X]); // the 20 ms closure held for 40 ms
/// assert_eq!((cues[2].start, cues[2].end), (0.08, 0.12));
/// ```
pub fn cues_holding(
    shapes: &[Shape],
    held: &[bool],
    frame_rate: f64,
    duration: f64,
    set: &ShapeSet,
    min_hold: f64,
) -> Vec<Cue> {
    let rest = set.rest();
    let end = duration.max(0.0);
    if shapes.is_empty() || frame_rate.is_nan() || frame_rate <= 0.0 || end <= 0.0 {
        return vec![Cue {
            start: 0.0,
            end,
            shape: rest,
        }];
    }
    // Runs in frames: (start, end, shape, held).
    let mut runs: Vec<(usize, usize, Shape, bool)> = Vec::new();
    for (t, &s) in shapes.iter().enumerate() {
        let s = set.map(s);
        let h = held.get(t).copied().unwrap_or(false);
        match runs.last_mut() {
            Some(r) if r.2 == s => {
                r.1 = t + 1;
                r.3 |= h;
            }
            _ => runs.push((t, t + 1, s, h)),
        }
    }
    let min_frames = (min_hold * frame_rate).round() as usize;
    let len = |r: &(usize, usize, Shape, bool)| r.1 - r.0;
    // Joins neighbours that share a shape (after a run between them went).
    let join = |runs: &mut Vec<(usize, usize, Shape, bool)>| {
        runs.retain(|r| r.1 > r.0);
        let mut k = 0;
        while k + 1 < runs.len() {
            if runs[k].2 == runs[k + 1].2 {
                runs[k].1 = runs[k + 1].1;
                runs[k].3 |= runs[k + 1].3;
                runs.remove(k + 1);
            } else {
                k += 1;
            }
        }
    };
    // Widen every short held run into its unheld neighbours. Each step either gives the run
    // its hold or uses a neighbour up, so this ends.
    loop {
        let widenable = |i: usize, runs: &[(usize, usize, Shape, bool)]| {
            let left = i
                .checked_sub(1)
                .filter(|&l| !runs[l].3)
                .map_or(0, |l| len(&runs[l]));
            let right = runs.get(i + 1).filter(|r| !r.3).map_or(0, len);
            (left, right)
        };
        let Some(i) = (0..runs.len()).find(|&i| {
            let (l, r) = widenable(i, &runs);
            runs[i].3 && len(&runs[i]) < min_frames && l + r > 0
        }) else {
            break;
        };
        let need = min_frames - len(&runs[i]);
        let (avail_l, avail_r) = widenable(i, &runs);
        let mut take_l = (need / 2).min(avail_l);
        let take_r = (need - take_l).min(avail_r);
        take_l = (need - take_r).min(avail_l);
        if take_l > 0 {
            runs[i - 1].1 -= take_l;
            runs[i].0 -= take_l;
        }
        if take_r > 0 {
            runs[i + 1].0 += take_r;
            runs[i].1 += take_r;
        }
        join(&mut runs);
    }
    // Merge the shortest too-short run first, repeatedly: the result does not depend on the
    // scan direction.
    while runs.len() > 1 {
        let Some((i, _)) = runs
            .iter()
            .enumerate()
            .filter(|(_, r)| !r.3 && len(r) < min_frames)
            .min_by_key(|(i, r)| (len(r), *i))
        else {
            break;
        };
        let o = runs[i].2.openness();
        let left = i.checked_sub(1);
        let right = (i + 1 < runs.len()).then_some(i + 1);
        let j = match (left, right) {
            // A held run does not take its neighbours' frames while another neighbour can.
            (Some(l), Some(r)) if runs[l].3 != runs[r].3 => {
                if runs[l].3 {
                    r
                } else {
                    l
                }
            }
            (Some(l), Some(r)) => {
                let dl = (runs[l].2.openness() - o).abs();
                let dr = (runs[r].2.openness() - o).abs();
                if dl <= dr {
                    l
                } else {
                    r
                }
            }
            (Some(l), None) => l,
            (None, Some(r)) => r,
            (None, None) => break,
        };
        let (a, b) = (runs[i].0.min(runs[j].0), runs[i].1.max(runs[j].1));
        let (keep, h) = (runs[j].2, runs[j].3);
        let lo = i.min(j);
        runs[lo] = (a, b, keep, h);
        runs.remove(lo + 1);
        // Neighbours of the merged run may now share its shape.
        join(&mut runs);
    }
    let to_time = |f: usize| ((f as f64 / frame_rate) * 100.0).round() / 100.0;
    let mut cues: Vec<Cue> = runs
        .iter()
        .map(|&(a, b, s, _)| Cue {
            start: to_time(a),
            end: to_time(b),
            shape: s,
        })
        .filter(|c| c.end > c.start)
        .collect();
    if let Some(first) = cues.first_mut() {
        first.start = 0.0;
    }
    let end = (end * 100.0).floor() / 100.0;
    cues.retain(|c| c.start < end);
    match cues.last_mut() {
        Some(last) => last.end = end,
        None => cues.push(Cue {
            start: 0.0,
            end,
            shape: rest,
        }),
    }
    cues
}

/// The shape shown at time `t` (seconds) by a cue track (the rest shape outside it).
pub fn shape_at(cues: &[Cue], t: f64, rest: Shape) -> Shape {
    let i = cues.partition_point(|c| c.start <= t);
    match i.checked_sub(1).map(|i| cues[i]) {
        Some(c) if t < c.end => c.shape,
        _ => rest,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extended_shapes_fall_back_as_rhubarb() {
        let basic = ShapeSet::parse("").unwrap();
        assert_eq!(basic.map(Shape::G), Shape::B);
        assert_eq!(basic.map(Shape::H), Shape::C);
        assert_eq!(basic.map(Shape::X), Shape::A);
        assert_eq!(basic.map(Shape::D), Shape::D);
        let gx = ShapeSet::parse("GX").unwrap();
        assert!(gx.g && !gx.h && gx.x);
        assert_eq!(gx.map(Shape::H), Shape::C);
        assert_eq!(gx.rest(), Shape::X);
        assert!(ShapeSet::parse("GQ").is_err());
        for s in Shape::ALL {
            assert_eq!(Shape::from_letter(s.letter()), Some(s));
            assert!(s.basic().is_basic());
        }
    }

    #[test]
    fn decision_follows_articulators_then_opening() {
        let r = ShapeRules::default();
        let speech = ShapeEvidence {
            opening: 0.55,
            ..Default::default()
        };
        assert_eq!(r.decide(&speech), Shape::C);
        assert_eq!(
            r.decide(&ShapeEvidence {
                opening: 0.9,
                ..speech
            }),
            Shape::D
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                opening: 0.3,
                ..speech
            }),
            Shape::B
        );
        // Nearly shut lips read as closed even when the articulators are unsure.
        assert_eq!(
            r.decide(&ShapeEvidence {
                opening: 0.05,
                ..speech
            }),
            Shape::A
        );
        // A lateral with the mouth nearly closed is B, not H.
        assert_eq!(
            r.decide(&ShapeEvidence {
                lateral: 0.99,
                opening: 0.3,
                ..speech
            }),
            Shape::B
        );
        // A pause with the mouth at rest is X; a "pause" with the mouth already opening for
        // the next sound is shaped by the opening.
        assert_eq!(
            r.decide(&ShapeEvidence {
                silence: 0.99,
                opening: 0.1,
                ..speech
            }),
            Shape::X
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                silence: 0.99,
                ..speech
            }),
            Shape::C
        );
        // Closed lips by the articulators, unless the visual estimate says the mouth is open.
        assert_eq!(
            r.decide(&ShapeEvidence {
                lips_closed: 0.99,
                opening: 0.2,
                ..speech
            }),
            Shape::A
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                lips_closed: 0.99,
                ..speech
            }),
            Shape::C
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                rounded: 0.99,
                opening: 0.3,
                ..speech
            }),
            Shape::F
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                rounded: 0.99,
                opening: 0.6,
                ..speech
            }),
            Shape::E
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                labiodental: 0.99,
                ..speech
            }),
            Shape::G
        );
        assert_eq!(
            r.decide(&ShapeEvidence {
                lateral: 0.99,
                ..speech
            }),
            Shape::H
        );
    }

    #[test]
    fn labels_decide_closure_rest_and_the_open_floor() {
        use PhoneClass::*;
        let r = ShapeRules::default();
        // The estimate trusted (no jaw): the label's class alone decides.
        let with = |class, opening| ShapeEvidence {
            label: Some(Label { class, jaw: None }),
            opening,
            ..Default::default()
        };
        // A labelled bilabial is closed however open the estimate.
        assert_eq!(r.decide(&with(Bilabial, 0.8)), Shape::A);
        // No A in a labelled vowel or consonant, even with a nearly shut estimate and the
        // articulators sure of a closure (without the label both would be A).
        for class in [OpenVowel, Other, Rounded, Lateral] {
            let e = ShapeEvidence {
                lips_closed: 0.99,
                ..with(class, 0.05)
            };
            assert_ne!(r.decide(&e), Shape::A, "{class:?}");
            assert_eq!(r.decide(&ShapeEvidence { label: None, ..e }), Shape::A);
        }
        // An open vowel is at least C; the opening still grades C and D, rounding gives E.
        assert_eq!(r.decide(&with(OpenVowel, 0.05)), Shape::C);
        assert_eq!(r.decide(&with(OpenVowel, 0.9)), Shape::D);
        let ao = ShapeEvidence {
            slightly_rounded: 0.99,
            ..with(OpenVowel, 0.3)
        };
        assert_eq!(r.decide(&ao), Shape::E);
        // F, V are G; L is H when open enough, else by the opening; rounded lips F or E.
        assert_eq!(r.decide(&with(Labiodental, 0.5)), Shape::G);
        assert_eq!(r.decide(&with(Lateral, 0.5)), Shape::H);
        assert_eq!(r.decide(&with(Lateral, 0.3)), Shape::B);
        assert_eq!(r.decide(&with(Rounded, 0.3)), Shape::F);
        assert_eq!(r.decide(&with(Rounded, 0.6)), Shape::E);
        // The articulators' labiodental or lateral does not override another label.
        let e = ShapeEvidence {
            labiodental: 0.99,
            lateral: 0.99,
            ..with(Other, 0.3)
        };
        assert_eq!(r.decide(&e), Shape::B);
        // Only labelled silence rests: explicit silence always, an aligned pause while the
        // mouth is at rest; a speech label never does, whatever the silence posterior.
        let hushed = ShapeEvidence {
            hushed: true,
            ..with(Silence, 0.6)
        };
        assert_eq!(r.decide(&hushed), Shape::X);
        assert_eq!(r.decide(&with(Silence, 0.1)), Shape::X);
        assert_eq!(r.decide(&with(Silence, 0.6)), Shape::C);
        let speech = ShapeEvidence {
            silence: 0.99,
            hushed: true,
            ..with(Other, 0.1)
        };
        assert_eq!(r.decide(&speech), Shape::B);
        for p in 0..crate::phones::N_PHONES {
            let want = matches!(crate::phones::phone_name(p), "M" | "B" | "P");
            assert_eq!(PhoneClass::of(p) == Bilabial, want);
        }
    }

    #[test]
    fn a_known_vowel_is_as_open_as_its_height() {
        let r = ShapeRules::default();
        let id = |p| crate::phones::phone_id(p).unwrap();
        // Another voice's estimate, compressed to the middle for every vowel.
        let vowel = |p| ShapeEvidence {
            label: Some(Label::of(id(p))),
            opening: 0.55,
            ..Default::default()
        };
        assert_eq!(r.decide(&vowel("AE")), Shape::D);
        assert_eq!(r.decide(&vowel("EH")), Shape::C);
        assert_eq!(r.decide(&vowel("IY")), Shape::B);
        // Without the phone's jaw, or with the estimate trusted, all three are its C.
        let estimate_only = ShapeRules {
            phone_jaw: 0.0,
            ..r
        };
        for p in ["AE", "EH", "IY"] {
            assert_eq!(estimate_only.decide(&vowel(p)), Shape::C, "{p}");
            let mut trusted = vowel(p);
            trusted.label = trusted.label.map(|l| Label { jaw: None, ..l });
            assert_eq!(r.decide(&trusted), Shape::C, "{p}");
        }
        // A pause is shaped by the estimate alone: silence's jaw does not shut it.
        let pause = ShapeEvidence {
            label: Some(Label::of(id("sil"))),
            opening: 0.5,
            ..Default::default()
        };
        assert_eq!(r.decide(&pause), Shape::C);
        // The table orders the vowels by height.
        assert!(jaw_opening(id("AA")) > jaw_opening(id("AH")));
        assert!(jaw_opening(id("AH")) > jaw_opening(id("EH")));
        assert!(jaw_opening(id("EH")) > jaw_opening(id("IH")));
        assert!(jaw_opening(id("IH")) > jaw_opening(id("IY")));
        assert!(ShapeRules {
            phone_jaw: 1.5,
            ..r
        }
        .validate()
        .is_err());
    }

    #[test]
    fn a_held_closure_is_widened_to_the_minimum_hold() {
        use Shape::*;
        let set = ShapeSet::default();
        // 30 ms of A between vowels, a 40 ms hold: merged away unless held.
        let mut f = vec![C; 10];
        f.extend([A; 3]);
        f.extend([C; 10]);
        let plain = cues_from_frames(&f, 100.0, 0.23, &set, 0.04);
        assert!(plain.iter().all(|c| c.shape != A), "{plain:?}");
        let held: Vec<bool> = f.iter().map(|&s| s == A).collect();
        let cues = cues_holding(&f, &held, 100.0, 0.23, &set, 0.04);
        let a: Vec<&Cue> = cues.iter().filter(|c| c.shape == A).collect();
        assert_eq!(a.len(), 1, "{cues:?}");
        assert!(a[0].start <= 0.10 && a[0].end >= 0.13, "{cues:?}");
        assert!((a[0].end - a[0].start - 0.04).abs() < 1e-9, "{cues:?}");
        // A short run beside a held one goes to its other neighbour, not into the closure.
        let mut g = vec![C; 10];
        g.push(B);
        g.extend([A; 5]);
        g.extend([C; 10]);
        let held: Vec<bool> = g.iter().map(|&s| s == A).collect();
        let cues = cues_holding(&g, &held, 100.0, 0.26, &set, 0.04);
        let shapes: Vec<Shape> = cues.iter().map(|c| c.shape).collect();
        assert_eq!(shapes, [C, A, C], "{cues:?}");
        assert_eq!((cues[1].start, cues[1].end), (0.11, 0.16));
        // A held run at the start widens into the only neighbour it has.
        let mut h = vec![A; 1];
        h.extend([D; 10]);
        let cues = cues_holding(&h, &[true], 100.0, 0.11, &set, 0.04);
        assert_eq!((cues[0].shape, cues[0].end), (A, 0.04), "{cues:?}");
    }

    #[test]
    fn explicit_silence_rests_unless_breaths_are_asked_for() {
        // A silent frame with the mouth open (the inhale before a phrase).
        let inhale = ShapeEvidence {
            silence: 0.99,
            opening: 0.6,
            ..Default::default()
        };
        let hushed = ShapeEvidence {
            hushed: true,
            ..inhale
        };
        let r = ShapeRules::default();
        let breaths = ShapeRules { breaths: true, ..r };
        assert_eq!(r.decide(&inhale), Shape::C);
        assert_eq!(r.decide(&hushed), Shape::X);
        assert_eq!(breaths.decide(&hushed), Shape::C);
        // Speech is never hushed into X.
        let speech = ShapeEvidence {
            silence: 0.1,
            ..hushed
        };
        assert_eq!(r.decide(&speech), Shape::C);
    }

    #[test]
    fn cues_cover_the_duration_and_respect_min_hold() {
        use Shape::*;
        // 10 ms frames: X×20, D×1 (flicker), X×9, C×15, B×2, C×10, X×13 → 0.70 s.
        let mut f = vec![X; 20];
        f.push(D);
        f.extend([X; 9]);
        f.extend([C; 15]);
        f.extend([B; 2]);
        f.extend([C; 10]);
        f.extend([X; 13]);
        let set = ShapeSet::default();
        let cues = cues_from_frames(&f, 100.0, 0.705, &set, 0.04);
        let shapes: Vec<Shape> = cues.iter().map(|c| c.shape).collect();
        assert_eq!(shapes, vec![X, C, X], "{cues:?}");
        assert_eq!(cues[0].start, 0.0);
        assert!((cues[1].start - 0.30).abs() < 1e-9);
        assert!((cues.last().unwrap().end - 0.70).abs() < 1e-9);
        for w in cues.windows(2) {
            assert_eq!(w[0].end, w[1].start);
            assert!(w[0].shape != w[1].shape);
        }
        // Without a minimum hold every run is kept.
        let all = cues_from_frames(&f, 100.0, 0.705, &set, 0.0);
        assert_eq!(all.len(), 7);
        assert_eq!(shape_at(&all, 0.205, X), D);
        // Basic set: X becomes A.
        let basic = cues_from_frames(&f, 100.0, 0.705, &ShapeSet::parse("").unwrap(), 0.04);
        assert_eq!(basic[0].shape, A);
    }
}
