//! What Baum–Welch inversion (eqs. 7–8) needs of a model, whatever its structure.
//!
//! Every system — AVPM (phone loop), AVTM (triphone network), AVAM (the DBN compiled to its
//! sparse product state space over sub-phone state × articulators) — presents itself as a
//! [`mouthsync_hmm::StateGraph`] whose states point at *emitters*, and answers two questions
//! about its emitters: the joint log-likelihood of an audio frame with a visual estimate, and the
//! precision-weighted sufficient statistics of its visual Gaussians for the M-step. The one
//! inversion routine in [`crate::invert`] does the rest, so HMMI and DBNI are the same code.

use mouthsync_hmm::StateGraph;

/// A trained audio-visual model, seen by inversion.
pub trait AvStructure: Sync {
    /// Per-utterance cache of everything that depends on the audio only (it is fixed during
    /// inversion): e.g. per-component audio log-likelihoods.
    type AudioCache: Sync;

    /// The decoding network over which γ is computed.
    fn graph(&self) -> &StateGraph;

    /// Number of emitters referenced by the graph's states (`graph.emission(s) < n_emitters`).
    fn n_emitters(&self) -> usize;

    /// Precomputes the audio-only part for an utterance (`audio` row-major `T × 39`).
    fn audio_cache(&self, audio: &[f32], n_frames: usize) -> Self::AudioCache;

    /// `log p(a_t, v_t | e)` for every emitter `e` at frame `t`, written to `out[e]`, where `v_t`
    /// is the current visual estimate for the frame (90 values).
    fn log_emissions(&self, cache: &Self::AudioCache, t: usize, visual: &[f64], out: &mut [f64]);

    /// Adds to `num`/`den` (90 each) the eq. 8 statistics of emitter `e` at frame `t` with state
    /// posterior `gamma`: `Σ_k γ r_k Σ_k⁻¹ μ_k` and `Σ_k γ r_k Σ_k⁻¹`, over the emitter's visual
    /// mixture components `k`, with `r_k` the component's responsibility given the audio frame
    /// and the current visual estimate.
    // Hot path (per frame and emitter): plain arguments rather than a struct built per call.
    #[allow(clippy::too_many_arguments)]
    fn accumulate_visual(
        &self,
        cache: &Self::AudioCache,
        t: usize,
        e: usize,
        visual: &[f64],
        gamma: f64,
        num: &mut [f64],
        den: &mut [f64],
    );

    /// The starting point of inversion: the global mean of all visual Gaussians (paper §IV-A4).
    fn visual_global_mean(&self) -> Vec<f64>;

    /// The visual estimate from the audio alone (visual stream marginalised), row-major `T × 90`,
    /// from the utterance's cache (`n_frames` of it): the [`crate::invert::Init::AudioOnly`]
    /// starting point. Inversion builds the cache once for the start and the iterations (an
    /// AVAM's cache holds its visual network's predictions, the costliest part).
    fn audio_only_visual_cached(
        &self,
        cache: &Self::AudioCache,
        n_frames: usize,
        beam: Option<f64>,
    ) -> crate::Result<Vec<f64>>;

    /// [`Self::audio_only_visual_cached`] from the audio (validated, then cached).
    fn audio_only_visual(
        &self,
        audio: &[f32],
        n_frames: usize,
        beam: Option<f64>,
    ) -> crate::Result<Vec<f64>> {
        crate::validation::validate_audio(audio, n_frames)?;
        self.audio_only_visual_cached(&self.audio_cache(audio, n_frames), n_frames, beam)
    }
}
