// channel/aerial — the radio models a link can use: the paper's free space (eq. 2) and the 3GPP
// channel models for aerial users of TR 36.777 Annex B (UMa-AV, UMi-AV, RMa-AV): LoS probability,
// LoS/NLoS path loss, log-normal shadow fading, and the coverage probability they give a link.
//
// External documentation: 3GPP TR 36.777 V15.0.0 Annex B (Tables B-1, B-2, B-3); 3GPP TR 38.901
// V16 §7.4 (the terrestrial rows the AV tables refer to); SPEC.md "Radio models"; docs/radio.md.
// Units: metres, hertz in the API; inside the formulas f is in GHz (f = carrier_hz / 1e9), as
// the TR writes them. d_2D is the horizontal, d_3D the 3D station–UAV distance, h the UAV's height
// above ground (h_UT of the TR). log means log10.
//
// What is implemented, row by row (AV rows of TR 36.777; "u" = log10(h)):
//   Table B-1, LoS probability, with P = 1 for d_2D ≤ d1 and otherwise
//     P = d1/d_2D + exp(−d_2D/p1)·(1 − d1/d_2D):
//     UMa-AV, 22.5 m < h ≤ 100 m: p1 = 4300·u − 3800, d1 = max(460·u − 700, 18);
//             100 m < h ≤ 300 m: P = 1.
//     UMi-AV, 22.5 m < h ≤ 300 m: p1 = 233.98·u − 0.95, d1 = max(294.05·u − 432.94, 18).
//     RMa-AV, 10 m < h ≤ 40 m: p1 = max(15021·u − 16053, 1000), d1 = max(1350.8·u − 1602, 18);
//             40 m < h ≤ 300 m: P = 1.
//   Table B-2, path loss (all single-slope in d_3D: the AV rows have no breakpoint distance):
//     UMa-AV LoS  (22.5 m < h ≤ 300 m, d_2D ≤ 4 km):  28.0 + 22·log(d_3D) + 20·log(f)
//     UMa-AV NLoS (22.5 m < h ≤ 300 m, d_2D ≤ 4 km):  −17.5 + (46 − 7·u)·log(d_3D) +
//     20·log(40π·f/3)
//       (no max with the LoS loss in this row: the TR gives none, unlike UMi/RMa)
//     UMi-AV LoS  (22.5 m < h ≤ 300 m, d_2D ≤ 4 km):
//       max(PL_FS, 30.9 + (22.25 − 0.5·u)·log(d_3D) + 20·log(f)),
//       PL_FS = 20·log(d_3D) + 20·log(f) + 32.45 (free space with f in GHz; −27.55 is the constant
//       for f in MHz, a known slip of public implementations; +32.45 equals paper eq. 2)
//     UMi-AV NLoS (22.5 m < h ≤ 300 m, d_2D ≤ 4 km):
//       max(PL_UMi-AV-LoS, 32.4 + (43.2 − 7.6·u)·log(d_3D) + 20·log(f))
//     RMa-AV LoS  (10 m < h ≤ 300 m, d_2D ≤ 10 km):  max(23.9 − 1.8·u, 20)·log(d_3D) +
//     20·log(40π·f/3) RMa-AV NLoS (10 m < h ≤ 300 m, d_2D ≤ 10 km):
//       max(PL_RMa-AV-LoS, −12 + (35 − 5.3·u)·log(d_3D) + 20·log(40π·f/3))
//   Table B-3, shadow fading σ (dB):
//     UMa-AV: LoS 4.64·exp(−0.0066·h), NLoS 6;  UMi-AV: LoS max(5·exp(−0.01·h), 2), NLoS 8;
//     RMa-AV: LoS 4.2·exp(−0.0046·h), NLoS 6.
//
// Heights outside the AV rows (SPEC): below the range every h-dependent term uses the lowest
// height (22.5 m UMa-AV/UMi-AV, 10 m RMa-AV), so the TR 38.901 terrestrial rows the AV tables
// name for 1.5 m ≤ h ≤ 22.5 m (resp. 10 m) are deliberately NOT used. For the record, they are
// TR 38.901 Table 7.4.2-1 (LoS probability: UMa 18/d + exp(−d/63)·(1 − 18/d) times
// (1 + C'(h)·5/4·(d/100)³·exp(−d/150)), C' = 0 for h ≤ 13 m, ((h − 13)/10)^1.5 up to 23 m;
// UMi 18/d + exp(−d/36)·(1 − 18/d); RMa exp(−(d − 10)/1000); all 1 for d ≤ 18 m, resp. 10 m),
// Table 7.4.1-1 (path loss: UMa LoS 28 + 22·log(d_3D) + 20·log(f) up to the breakpoint
// d'_BP = 4·h'_BS·h'_UT·f_Hz/c, h' = h − 1 m, then 28 + 40·log(d_3D) + 20·log(f) −
// 9·log(d'_BP² + (h_BS − h_UT)²); UMa NLoS max(PL_LoS, 13.54 + 39.08·log(d_3D) + 20·log(f) −
// 0.6·(h_UT − 1.5)); UMi LoS 32.4 + 21·log(d_3D) + 20·log(f), after d'_BP 32.4 + 40·log(d_3D) +
// 20·log(f) − 9.5·log(d'_BP² + (h_BS − h_UT)²); UMi NLoS max(PL_LoS, 35.3·log(d_3D) + 22.4 +
// 21.3·log(f) − 0.3·(h_UT − 1.5)); RMa LoS PL1 = 20·log(40π·d_3D·f/3) + min(0.03·h_B^1.72, 10)·
// log(d_3D) − min(0.044·h_B^1.72, 14.77) + 0.002·log(h_B)·d_3D (h_B the mean building height) up
// to d_BP = 2π·h_BS·h_UT·f_Hz/c, then PL1(d_BP) + 40·log(d_3D/d_BP); RMa NLoS max(PL_LoS, 161.04 −
// 7.1·log(W) + 7.5·log(h_B) − (24.37 − 3.7·(h_B/h_BS)²)·log(h_BS) + (43.42 − 3.1·log(h_BS))·
// (log(d_3D) − 3) + 20·log(f) − (3.2·(log(11.75·h_UT))² − 4.97)), W the street width) and
// σ = 4/6 (UMa), 4/7.82 (UMi), 4 (6 after d_BP)/8 (RMa).
// They need street widths, building and effective environment heights the mission does not have,
// and they describe a UE near the ground, which a planner's UAV is not.
// Above the top of the range (300 m) the TR has no model; the h-dependent terms use 300 m (LoS
// probability 1 for UMa-AV/RMa-AV, the 300 m slopes and σ), with the true d_2D and d_3D. Beyond the
// rows' d_2D limits (4 km, 10 km) the same formulas are extrapolated. d_3D below 1 m is taken as
// 1 m, as for eq. 2. The TR fits these rows for terrestrial masts (UMa 25 m, UMi 10 m, RMa 35 m);
// a station's own height enters only through d_3D (and its antenna's angles), so an aerial station
// gets the same formulas.
// Part of the channel leaf (standard library only; free space is channel.hpp's path_loss_db).
#pragma once

#include <limits>
#include <optional>
#include <string_view>

namespace uavplan::channel {

/// `radio.model` (SPEC "Radio models").
enum class RadioModel { free_space, uma_av, umi_av, rma_av };

/// "free_space", "3gpp-uma-av", "3gpp-umi-av", "3gpp-rma-av": the mission file's spelling.
const char* to_string(RadioModel model);

/// Inverse of to_string; std::nullopt for any other text.
std::optional<RadioModel> parse_radio_model(std::string_view text);

/// The UAV heights an AV model's rows cover, [lo_m, hi_m]: 22.5–300 m (UMa-AV, UMi-AV), 10–300 m
/// (RMa-AV). Free space: no height dependence, [0, +inf].
struct HeightRange {
  double lo_m{0.0};
  double hi_m{0.0};
};
HeightRange height_range(RadioModel model);

/// The height every h-dependent term uses: h clamped to height_range(model) (see the header).
double model_height_m(RadioModel model, double h_m);

/// One model evaluated at one UAV height and carrier: the h- and f-dependent coefficients of
/// Tables B-1..B-3 computed once, so that a query point pays the logarithms of h and f once for
/// all its stations. Free space: P_LoS = 1, both losses eq. 2, σ = 0.
class AerialChannel {
 public:
  AerialChannel(RadioModel model, double h_m, double carrier_hz);

  /// Table B-1 at d_2D (1 for free space).
  double los_probability(double d2d_m) const;
  /// Table B-2 LoS and NLoS rows at d_3D (both eq. 2 for free space), sharing one logarithm.
  struct PathLosses {
    double los_db{0.0};
    double nlos_db{0.0};
  };
  PathLosses path_losses_db(double d3d_m) const;
  /// Table B-3 (0 for free space: no shadowing).
  double sigma_los_db() const { return sigma_los_db_; }
  double sigma_nlos_db() const { return sigma_nlos_db_; }

  RadioModel model() const { return model_; }
  /// The height the coefficients use (model_height_m).
  double height_m() const { return h_m_; }

 private:
  RadioModel model_;
  double h_m_;
  double carrier_hz_;
  bool los_certain_{true};                         // Table B-1 rows with P_LoS = 1 (and free space)
  double d1_m_{0.0}, p1_m_{1.0};                   // Table B-1
  double los_offset_db_{0.0}, los_slope_db_{0.0};  // PL_LoS  = offset + slope·log10(d_3D)
  double nlos_offset_db_{0.0}, nlos_slope_db_{0.0};  // PL_NLoS = offset + slope·log10(d_3D)
  bool los_floor_free_space_{false};                 // UMi-AV LoS: max with free space
  double free_space_offset_db_{0.0};
  bool nlos_floor_los_{false};  // UMi-AV, RMa-AV NLoS: max with the LoS loss
  double sigma_los_db_{0.0}, sigma_nlos_db_{0.0};
};

/// Table B-1: LoS probability at horizontal distance d2d_m and UAV height h_m (1 for free space).
double los_probability(RadioModel model, double d2d_m, double h_m);
/// Table B-2 LoS row; free space: eq. 2.
double path_loss_los_db(RadioModel model, double d3d_m, double h_m, double carrier_hz);
/// Table B-2 NLoS row; free space: eq. 2.
double path_loss_nlos_db(RadioModel model, double d3d_m, double h_m, double carrier_hz);
/// Table B-3 LoS σ in dB (0 for free space).
double shadow_fading_los_db(RadioModel model, double h_m);
/// Table B-3 NLoS σ in dB (0 for free space).
double shadow_fading_nlos_db(RadioModel model, double h_m);

/// The large-scale statistics of one station–point link (what `uavplan radio` reports).
struct LinkStats {
  double d2d_m{0.0};
  double d3d_m{0.0};
  double p_los{1.0};
  double pl_los_db{0.0};
  double pl_nlos_db{0.0};
  double sigma_los_db{0.0};
  double sigma_nlos_db{0.0};
  double gain_db{0.0};  ///< antenna gain towards the point (0 isotropic)
};

/// Gaussian tail Q(x) = P(X > x), X ~ N(0, 1): ½·erfc(x/√2).
double q_function(double x);

/// SPEC: p = P_LoS·Q((PL_LoS − PL_max)/σ_LoS) + (1 − P_LoS)·Q((PL_NLoS − PL_max)/σ_NLoS): the
/// probability that the shadowed loss stays within pl_max_db (the loss the link budget allows,
/// tx_power + gain − noise − min_snr). A σ of 0 (free space) makes its term a step: 1 when
/// PL ≤ PL_max, else 0 — eq. 2's deterministic coverage.
double coverage_probability(const LinkStats& link, double pl_max_db);

/// LoS-probability-weighted mean received power in mW (SPEC's interference power):
/// P_LoS·10^((tx + gain − PL_LoS)/10) + (1 − P_LoS)·10^((tx + gain − PL_NLoS)/10). The median
/// power of each state: shadowing's log-normal mean factor is not applied.
double mean_received_power_mw(const LinkStats& link, double tx_power_dbm);

}  // namespace uavplan::channel
