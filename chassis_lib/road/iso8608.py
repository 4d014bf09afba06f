"""Random road profiles of the ISO 8608 classes, for the left and the right wheel track.

tum2016 (Section 3.3) drives its model over an ISO 8608 class B road ("type 'B' road
[19]", the road profile "generated as described in [18]"). :func:`iso8608_profile`
generates such a profile, seeded and reproducible, for two parallel tracks whose
correlation follows the coherence of an isotropic road surface.

ISO 8608 describes the displacement power spectral density (one-sided, over the
spatial frequency n [cycles/m]) by the fitted straight line

.. math:: G_d(n) = G_d(n_0) \\left(\\frac{n}{n_0}\\right)^{-w},
          \\qquad n_0 = 0.1\\ \\text{cycles/m},

with the waviness w = 2 for the classification. The classes A to H have the geometric
mean values G_d(n_0) = 16, 64, 256, ... x 1e-6 m^3, a factor 4 from class to class, and
each class spans a factor 2 either side of its mean (B: 32e-6 to 128e-6 m^3) [1]_.

Generation (inverse FFT with random phases, the "sum of cosines" of [2]_ evaluated by
FFT): on a profile of period L with the lines n_k = k / L inside the band,

.. math:: h_L(x) = \\sum_k a_k \\cos(2\\pi n_k x + \\varphi_k), \\qquad
          a_k = \\sqrt{2\\, G_d(n_k)\\, \\Delta n}, \\quad \\Delta n = 1/L,

with independent phases uniform in [0, 2 pi). The variance of each generated profile is
exactly sum_k G_d(n_k) dn, the Riemann sum of the PSD over the band. The right track
shares the left's phase with the weight of the coherence gamma(n) and adds an
independent part:

.. math:: h_R(x) = \\sum_k a_k \\left[\\gamma(n_k) \\cos(2\\pi n_k x + \\varphi_k)
          + \\sqrt{1 - \\gamma(n_k)^2}\\, \\cos(2\\pi n_k x + \\psi_k)\\right],

so that its expected PSD is G_d(n) and the cross-spectral density of the two tracks is
gamma(n) G_d(n). For an isotropic surface whose longitudinal PSD is the power law above,
the coherence of two tracks a distance B apart is (Kamash and Robson [3]_ for w = 2,
Bogsjö [4]_ in general)

.. math:: \\gamma(n) = \\frac{2}{\\Gamma(w/2)} \\left(\\frac{z}{2}\\right)^{w/2}
          K_{w/2}(z), \\qquad z = 2\\pi n B,

K being the modified Bessel function of the second kind; for w = 2 it is z K_1(z).
(Derivation: the isotropic 2-D spectrum S(kappa) ~ kappa^-(w+1) integrated across the
road, with and without the factor cos(2 pi m B).) gamma is 1 at long wavelengths and
falls to 0.5 near n = 0.2 / B.

References
----------
.. [1] ISO 8608:2016, Mechanical vibration - Road surface profiles - Reporting of
   measured data (classification of roads: G_d(n_0) by class at n_0 = 0.1 cycles/m
   with w = 2, over the band 0.011 to 2.83 cycles/m; first edition 1995).
.. [2] M. Agostinacchio, D. Ciampa, S. Olita, "The vibrations induced by surface
   irregularities in road pavements - a Matlab approach", Eur. Transp. Res. Rev. 6,
   267-275, 2014 (ISO 8608 profiles as sums of cosines).
.. [3] K. M. A. Kamash, J. D. Robson, "The application of isotropy in road surface
   modelling", J. Sound Vib. 57(1), 89-100, 1978.
.. [4] K. Bogsjö, "Coherence of road roughness in left and right wheel-path", Vehicle
   System Dynamics 46(S1), 599-609, 2008.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from chassis_lib.validation import (
    ParameterError,
    require_choice,
    require_finite_array,
    require_int,
    require_real,
)

__all__ = [
    "ISO8608_BAND",
    "REFERENCE_SPATIAL_FREQUENCY",
    "ROAD_CLASSES",
    "RoadProfile",
    "band_variance",
    "class_limits",
    "class_psd_level",
    "displacement_psd",
    "fit_psd",
    "iso8608_profile",
    "isotropic_coherence",
    "welch_coherence",
    "welch_psd",
]

#: ISO 8608 road classes, smoothest first.
ROAD_CLASSES = ("A", "B", "C", "D", "E", "F", "G", "H")
#: Reference spatial frequency n_0 of ISO 8608 [cycles/m].
REFERENCE_SPATIAL_FREQUENCY = 0.1
#: Spatial-frequency band of the ISO 8608 classification, 0.011 to 2.83 cycles/m
#: (wavelengths 91 m to 0.35 m): the default band of the generated profiles.
ISO8608_BAND = (0.011, 2.83)
_CLASS_A_LEVEL = 16e-6  # m^3, geometric mean of class A (ISO 8608)
_MAX_SAMPLES = 50_000_000  # 400 MB per track: a guard against a typo in dx


def class_psd_level(road_class: str) -> float:
    """Geometric mean G_d(n_0) of an ISO 8608 class [m^3].

    ``16e-6 * 4**k`` for the k-th class from A: A 16e-6, B 64e-6, C 256e-6, ...,
    H 262144e-6 m^3 (ISO 8608:2016, n_0 = 0.1 cycles/m).

    Raises
    ------
    ParameterError
        For a class other than A to H.
    """
    road_class = require_choice("road_class", road_class, ROAD_CLASSES)
    return _CLASS_A_LEVEL * 4.0 ** ROAD_CLASSES.index(road_class)


def class_limits(road_class: str) -> tuple[float, float]:
    """Lower and upper limit of G_d(n_0) of an ISO 8608 class [m^3].

    Half and twice the geometric mean (B: 32e-6 to 128e-6 m^3). ISO 8608 leaves class A
    open below and class H open above; the factor 2 is used for them as well, to draw
    their band.
    """
    level = class_psd_level(road_class)
    return 0.5 * level, 2.0 * level


def displacement_psd(
    spatial_frequency: np.ndarray | float,
    psd_level: float,
    *,
    waviness: float = 2.0,
    reference_frequency: float = REFERENCE_SPATIAL_FREQUENCY,
) -> np.ndarray:
    """ISO 8608 displacement PSD G_d(n) = G_d(n_0) (n / n_0)^-w [m^3].

    Parameters
    ----------
    spatial_frequency : array_like
        Spatial frequency n > 0 [cycles/m].
    psd_level : float
        G_d(n_0) [m^3], e.g. :func:`class_psd_level`.
    waviness : float
        Exponent w > 0 [-] (2 in ISO 8608's classification).
    reference_frequency : float
        n_0 [cycles/m].

    Returns
    -------
    numpy.ndarray
        One-sided displacement PSD [m^2/(cycles/m)] = [m^3].
    """
    n = require_finite_array("spatial_frequency", spatial_frequency)
    if np.any(n <= 0.0):
        raise ParameterError("spatial_frequency", spatial_frequency, "values > 0 cycles/m")
    level = require_real("psd_level", psd_level, low=0.0, low_open=True, unit="m^3")
    w = require_real("waviness", waviness, low=0.0, high=10.0, low_open=True)
    n0 = require_real("reference_frequency", reference_frequency, low=0.0, low_open=True)
    return level * (n / n0) ** (-w)


def band_variance(
    psd_level: float,
    band: tuple[float, float],
    *,
    waviness: float = 2.0,
    reference_frequency: float = REFERENCE_SPATIAL_FREQUENCY,
) -> float:
    """Integral of :func:`displacement_psd` over ``band`` [m^2]: the profile's variance.

    Parameters
    ----------
    psd_level : float
        G_d(n_0) [m^3].
    band : (float, float)
        Lower and upper spatial frequency [cycles/m], 0 < low < high.
    waviness, reference_frequency
        As in :func:`displacement_psd`.
    """
    low, high = _band("band", band)
    level = require_real("psd_level", psd_level, low=0.0, low_open=True, unit="m^3")
    w = require_real("waviness", waviness, low=0.0, high=10.0, low_open=True)
    n0 = require_real("reference_frequency", reference_frequency, low=0.0, low_open=True)
    if math.isclose(w, 1.0):
        return level * n0 * math.log(high / low)
    return level * n0**w * (high ** (1.0 - w) - low ** (1.0 - w)) / (1.0 - w)


def isotropic_coherence(
    spatial_frequency: np.ndarray | float, track_width: float, *, waviness: float = 2.0
) -> np.ndarray:
    """Coherence gamma(n) of two parallel tracks on an isotropic power-law road [-].

    ``gamma = 2 / Gamma(w/2) (z/2)^(w/2) K_(w/2)(z)``, ``z = 2 pi n B`` (Kamash and
    Robson 1978 for w = 2, where gamma = z K_1(z); Bogsjö 2008). It is the real
    cross-spectral density of the tracks divided by their PSD; a Welch estimate of the
    *magnitude-squared* coherence (:func:`welch_coherence`) estimates gamma^2.

    Parameters
    ----------
    spatial_frequency : array_like
        n >= 0 [cycles/m]; gamma(0) = 1.
    track_width : float
        Distance B between the tracks [m], > 0.
    waviness : float
        w of the longitudinal PSD [-], > 0.

    Returns
    -------
    numpy.ndarray
        gamma in (0, 1], same shape as ``spatial_frequency``.
    """
    n = require_finite_array("spatial_frequency", spatial_frequency)
    if np.any(n < 0.0):
        raise ParameterError("spatial_frequency", spatial_frequency, "values >= 0 cycles/m")
    width = require_real("track_width", track_width, low=0.0, high=10.0, low_open=True, unit="m")
    w = require_real("waviness", waviness, low=0.0, high=10.0, low_open=True)
    # scipy.special, like scipy.signal below, is imported where it is used: the two cost
    # ~1.5 s of CPU at import, in every kernel and sweep worker that builds a road
    from scipy import special

    order = 0.5 * w
    z = 2.0 * math.pi * n * width
    safe = np.where(z > 0.0, z, 1.0)
    gamma = 2.0 / special.gamma(order) * (0.5 * safe) ** order * special.kv(order, safe)
    return np.where(z > 0.0, gamma, 1.0)


@dataclass(frozen=True, eq=False)
class RoadProfile:
    """Elevation of the left and right wheel track over the distance.

    The profile is periodic with period :attr:`length`; the last sample repeats the
    first, so the net rise over one period is zero.

    Attributes
    ----------
    distance : numpy.ndarray
        Distance along the road [m], ``0, dx, ..., length``.
    left, right : numpy.ndarray
        Elevation of the left and right track [m], zero mean.
    road_class : str
        ISO 8608 class.
    psd_level : float
        G_d(n_0) of the class [m^3].
    waviness : float
        w [-].
    dx : float
        Sample spacing [m].
    seed : int
        Seed of the random phases.
    track_width : float or None
        Distance between the tracks [m]; ``None``: independent tracks.
    band : (float, float)
        Spatial-frequency band actually generated [cycles/m] (first and last line).
    """

    distance: np.ndarray
    left: np.ndarray
    right: np.ndarray
    road_class: str
    psd_level: float
    waviness: float
    dx: float
    seed: int
    track_width: float | None
    band: tuple[float, float]

    @property
    def length(self) -> float:
        """Period of the profile [m]."""
        return float(self.distance[-1])

    def psd(self, spatial_frequency: np.ndarray | float) -> np.ndarray:
        """The target PSD G_d(n) of the profile [m^3] (:func:`displacement_psd`)."""
        return displacement_psd(spatial_frequency, self.psd_level, waviness=self.waviness)

    def coherence(self, spatial_frequency: np.ndarray | float) -> np.ndarray:
        """The target coherence gamma(n) of the two tracks [-] (0 for independent ones)."""
        n = require_finite_array("spatial_frequency", spatial_frequency)
        if self.track_width is None:
            return np.zeros_like(n)
        return isotropic_coherence(n, self.track_width, waviness=self.waviness)

    @property
    def variance(self) -> float:
        """Variance of each track the generator aims at [m^2]: the PSD over the band."""
        return band_variance(self.psd_level, self.band, waviness=self.waviness)

    def elevation(self, position: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Left and right elevation [m] at ``position`` [m], linearly interpolated.

        Positions outside [0, length] wrap around the period (a wheel behind the start,
        at a negative position, sees the end of the profile).
        """
        x = require_finite_array("position", position)
        period = self.length
        left = np.interp(x, self.distance, self.left, period=period)
        right = np.interp(x, self.distance, self.right, period=period)
        return left, right


def _band(name: str, band: object) -> tuple[float, float]:
    if not isinstance(band, tuple | list) or len(band) != 2:
        raise ParameterError(name, band, "a pair (low, high) of spatial frequencies [cycles/m]")
    low = require_real(name + "[0]", band[0], low=0.0, low_open=True, unit="cycles/m")
    high = require_real(name + "[1]", band[1], low=low, low_open=True, unit="cycles/m")
    return low, high


def iso8608_profile(
    road_class: str,
    length: float,
    dx: float,
    seed: int,
    *,
    waviness: float = 2.0,
    track_width: float | None = None,
    band: tuple[float, float] = ISO8608_BAND,
) -> RoadProfile:
    """A seeded random road profile of an ISO 8608 class for two wheel tracks.

    Parameters
    ----------
    road_class : str
        ISO 8608 class, ``"A"`` to ``"H"`` (tum2016 uses ``"B"``).
    length : float
        Length of the profile [m], >= dx; rounded up to a whole number of steps. The
        profile is periodic with this period.
    dx : float
        Sample spacing [m], > 0. The band is cut at the Nyquist frequency 1/(2 dx).
    seed : int
        Seed (>= 0) of the ``numpy.random.Generator`` drawing the phases; the same
        seed gives the same profile.
    waviness : float
        Exponent w of the PSD [-], in (0, 10]; ISO 8608's classification uses 2.
    track_width : float or None
        Distance between the left and the right track [m], in (0, 10]: the tracks are
        correlated with :func:`isotropic_coherence`. ``None``: the right track is
        independent of the left (coherence 0).
    band : (float, float)
        Spatial frequencies generated [cycles/m]; default ISO 8608's 0.011 to 2.83
        cycles/m. Lines below 1/length are not representable and are left out.

    Returns
    -------
    RoadProfile
        Distance, left and right elevation [m] and the generation parameters.

    Raises
    ------
    ParameterError
        For an unknown class, dx <= 0, length < dx, waviness outside (0, 10], a bad
        seed or track width, or a band with no spectral line in it (profile too short
        or dx too coarse).

    Notes
    -----
    See the module docstring for the generator and the coherence model. The left
    track does not depend on ``track_width``: both tracks' phases are always drawn.
    """
    level = class_psd_level(road_class)
    step = require_real("dx", dx, low=0.0, high=1000.0, low_open=True, unit="m")
    total = require_real("length", length, low=step, high=1e7, unit="m")
    seed = require_int("seed", seed, low=0)
    w = require_real("waviness", waviness, low=0.0, high=10.0, low_open=True)
    if track_width is not None:
        track_width = require_real(
            "track_width", track_width, low=0.0, high=10.0, low_open=True, unit="m"
        )
    low, high = _band("band", band)

    count = max(2, math.ceil(total / step - 1e-9))
    if count > _MAX_SAMPLES:
        raise ParameterError(
            "length / dx", count, f"at most {_MAX_SAMPLES} samples (a larger dx or shorter length)"
        )
    period = count * step
    lines = np.arange(1, count // 2 + (count % 2))  # strictly below Nyquist
    frequency = lines / period
    inside = (frequency >= low * (1.0 - 1e-12)) & (frequency <= high * (1.0 + 1e-12))
    if not np.any(inside):
        raise ParameterError(
            "length",
            length,
            f"a profile long and fine enough to hold a spectral line in the band {low:g} to "
            f"{high:g} cycles/m (line spacing 1/length, Nyquist 1/(2 dx) = {0.5 / step:g})",
        )
    rng = np.random.default_rng(seed)
    phase_left = rng.uniform(0.0, 2.0 * math.pi, lines.size)
    phase_right = rng.uniform(0.0, 2.0 * math.pi, lines.size)
    amplitude = np.zeros(lines.size)
    amplitude[inside] = np.sqrt(
        2.0 * displacement_psd(frequency[inside], level, waviness=w) / period
    )
    if track_width is None:
        gamma = np.zeros(lines.size)
    else:
        gamma = isotropic_coherence(frequency, track_width, waviness=w)
    left_lines = amplitude * np.exp(1j * phase_left)
    right_lines = amplitude * (
        gamma * np.exp(1j * phase_left) + np.sqrt(1.0 - gamma**2) * np.exp(1j * phase_right)
    )
    spectrum = np.zeros((2, count // 2 + 1), dtype=complex)
    spectrum[0, lines] = 0.5 * count * left_lines
    spectrum[1, lines] = 0.5 * count * right_lines
    left, right = np.fft.irfft(spectrum, n=count, axis=1)
    used = frequency[inside]
    return RoadProfile(
        distance=step * np.arange(count + 1),
        left=np.append(left, left[0]),
        right=np.append(right, right[0]),
        road_class=road_class,
        psd_level=level,
        waviness=w,
        dx=step,
        seed=seed,
        track_width=track_width,
        band=(float(used[0]), float(used[-1])),
    )


def _segment(dx: float, segment_length: float, size: int) -> int:
    step = require_real("dx", dx, low=0.0, low_open=True, unit="m")
    segment = require_real("segment_length", segment_length, low=0.0, low_open=True, unit="m")
    samples = round(segment / step)
    if samples < 8 or samples > size:
        raise ParameterError(
            "segment_length",
            segment_length,
            f"between {8 * step:g} m and the profile length {size * step:g} m",
        )
    return samples


def welch_psd(
    elevation: np.ndarray, dx: float, segment_length: float
) -> tuple[np.ndarray, np.ndarray]:
    """Welch estimate of the one-sided displacement PSD of a profile.

    Hann window, 50 % overlap, mean removed per segment (``scipy.signal.welch``).

    Parameters
    ----------
    elevation : array_like
        Elevation samples [m], equally spaced.
    dx : float
        Sample spacing [m].
    segment_length : float
        Length of each Welch segment [m]; the frequency resolution is its inverse.

    Returns
    -------
    spatial_frequency : numpy.ndarray
        [cycles/m], from 0 to the Nyquist frequency.
    psd : numpy.ndarray
        Estimated G_d(n) [m^3]. With K averaged segments its relative standard
        deviation is about 1/sqrt(K) per frequency bin.
    """
    from scipy import signal  # imported here: see isotropic_coherence

    h = require_finite_array("elevation", elevation)
    samples = _segment(dx, segment_length, h.size)
    return signal.welch(h, fs=1.0 / dx, window="hann", nperseg=samples, detrend="constant")


def welch_coherence(
    left: np.ndarray, right: np.ndarray, dx: float, segment_length: float
) -> tuple[np.ndarray, np.ndarray]:
    """Welch estimate of the magnitude-squared coherence of two tracks [-].

    Same segments as :func:`welch_psd`; compare it with ``isotropic_coherence(n)**2``.
    The estimate is biased upwards by about 1/K for K segments where the true value is
    small.

    Returns
    -------
    spatial_frequency : numpy.ndarray
        [cycles/m].
    coherence : numpy.ndarray
        |G_LR|^2 / (G_LL G_RR) in [0, 1].
    """
    a = require_finite_array("left", left)
    b = require_finite_array("right", right)
    if a.shape != b.shape:
        raise ParameterError("right", b.shape, f"the shape of left {a.shape}")
    from scipy import signal  # imported here: see isotropic_coherence

    samples = _segment(dx, segment_length, a.size)
    return signal.coherence(a, b, fs=1.0 / dx, window="hann", nperseg=samples)


def fit_psd(
    spatial_frequency: np.ndarray,
    psd: np.ndarray,
    band: tuple[float, float],
    *,
    reference_frequency: float = REFERENCE_SPATIAL_FREQUENCY,
) -> tuple[float, float]:
    """Fit ISO 8608's straight line to an estimated PSD: G_d(n_0) [m^3] and w [-].

    Least squares of log G against log(n / n_0) over the bins inside ``band``, the way
    ISO 8608 fits a measured spectrum (there by octave bands).

    Returns
    -------
    psd_level : float
        Fitted G_d(n_0) [m^3].
    waviness : float
        Fitted w [-].
    """
    n = require_finite_array("spatial_frequency", spatial_frequency)
    g = require_finite_array("psd", psd)
    low, high = _band("band", band)
    use = (n >= low) & (n <= high) & (g > 0.0)
    if use.sum() < 2:
        raise ParameterError("band", band, "a band holding at least two estimated bins")
    slope, intercept = np.polyfit(np.log(n[use] / reference_frequency), np.log(g[use]), 1)
    return float(np.exp(intercept)), float(-slope)
