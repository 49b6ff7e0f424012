#include "channel/aerial.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "channel/channel.hpp"

namespace uavplan::channel {

const char* to_string(RadioModel model) {
  switch (model) {
    case RadioModel::free_space:
      return "free_space";
    case RadioModel::uma_av:
      return "3gpp-uma-av";
    case RadioModel::umi_av:
      return "3gpp-umi-av";
    case RadioModel::rma_av:
      return "3gpp-rma-av";
  }
  return "?";
}

std::optional<RadioModel> parse_radio_model(std::string_view text) {
  for (RadioModel m :
       {RadioModel::free_space, RadioModel::uma_av, RadioModel::umi_av, RadioModel::rma_av}) {
    if (text == to_string(m)) return m;
  }
  return std::nullopt;
}

HeightRange height_range(RadioModel model) {
  switch (model) {
    case RadioModel::uma_av:
    case RadioModel::umi_av:
      return {22.5, 300.0};
    case RadioModel::rma_av:
      return {10.0, 300.0};
    case RadioModel::free_space:
      break;
  }
  return {0.0, std::numeric_limits<double>::infinity()};
}

double model_height_m(RadioModel model, double h_m) {
  if (model == RadioModel::free_space) return h_m;
  const HeightRange r = height_range(model);
  return std::clamp(h_m, r.lo_m, r.hi_m);
}

AerialChannel::AerialChannel(RadioModel model, double h_m, double carrier_hz)
    : model_(model), h_m_(model_height_m(model, h_m)), carrier_hz_(carrier_hz) {
  if (model_ == RadioModel::free_space) return;
  const double u = std::log10(h_m_);
  const double f_ghz = carrier_hz_ / 1e9;
  const double log_f_db = 20.0 * std::log10(f_ghz);
  // 20·log10(40π·f/3): free space at 1 m with f in GHz (4π·1e9/c ≈ 40π/3).
  const double free_1m_db = 20.0 * std::log10(40.0 * std::numbers::pi * f_ghz / 3.0);
  switch (model_) {
    case RadioModel::uma_av:
      // Table B-1 UMa-AV: the 22.5–100 m row; P_LoS = 1 above 100 m.
      los_certain_ = h_m_ > 100.0;
      p1_m_ = 4300.0 * u - 3800.0;
      d1_m_ = std::max(460.0 * u - 700.0, 18.0);
      // Table B-2 UMa-AV.
      los_offset_db_ = 28.0 + log_f_db;
      los_slope_db_ = 22.0;
      nlos_offset_db_ = -17.5 + free_1m_db;
      nlos_slope_db_ = 46.0 - 7.0 * u;
      // Table B-3 UMa-AV.
      sigma_los_db_ = 4.64 * std::exp(-0.0066 * h_m_);
      sigma_nlos_db_ = 6.0;
      break;
    case RadioModel::umi_av:
      // Table B-1 UMi-AV: one row for 22.5–300 m.
      los_certain_ = false;
      p1_m_ = 233.98 * u - 0.95;
      d1_m_ = std::max(294.05 * u - 432.94, 18.0);
      // Table B-2 UMi-AV: LoS floored by free space, NLoS floored by LoS.
      los_offset_db_ = 30.9 + log_f_db;
      los_slope_db_ = 22.25 - 0.5 * u;
      los_floor_free_space_ = true;
      free_space_offset_db_ = 32.45 + log_f_db;
      nlos_offset_db_ = 32.4 + log_f_db;
      nlos_slope_db_ = 43.2 - 7.6 * u;
      nlos_floor_los_ = true;
      // Table B-3 UMi-AV.
      sigma_los_db_ = std::max(5.0 * std::exp(-0.01 * h_m_), 2.0);
      sigma_nlos_db_ = 8.0;
      break;
    case RadioModel::rma_av:
      // Table B-1 RMa-AV: the 10–40 m row; P_LoS = 1 above 40 m.
      los_certain_ = h_m_ > 40.0;
      p1_m_ = std::max(15021.0 * u - 16053.0, 1000.0);
      d1_m_ = std::max(1350.8 * u - 1602.0, 18.0);
      // Table B-2 RMa-AV: NLoS floored by LoS.
      los_offset_db_ = free_1m_db;
      los_slope_db_ = std::max(23.9 - 1.8 * u, 20.0);
      nlos_offset_db_ = -12.0 + free_1m_db;
      nlos_slope_db_ = 35.0 - 5.3 * u;
      nlos_floor_los_ = true;
      // Table B-3 RMa-AV.
      sigma_los_db_ = 4.2 * std::exp(-0.0046 * h_m_);
      sigma_nlos_db_ = 6.0;
      break;
    case RadioModel::free_space:
      break;
  }
}

double AerialChannel::los_probability(double d2d_m) const {
  if (los_certain_ || d2d_m <= d1_m_) return 1.0;
  const double r = d1_m_ / d2d_m;
  return r + std::exp(-d2d_m / p1_m_) * (1.0 - r);
}

AerialChannel::PathLosses AerialChannel::path_losses_db(double d3d_m) const {
  if (model_ == RadioModel::free_space) {
    const double pl = path_loss_db(d3d_m, carrier_hz_);
    return {pl, pl};
  }
  const double log_d = std::log10(std::max(d3d_m, 1.0));
  PathLosses pl;
  pl.los_db = los_offset_db_ + los_slope_db_ * log_d;
  if (los_floor_free_space_) pl.los_db = std::max(pl.los_db, free_space_offset_db_ + 20.0 * log_d);
  pl.nlos_db = nlos_offset_db_ + nlos_slope_db_ * log_d;
  if (nlos_floor_los_) pl.nlos_db = std::max(pl.nlos_db, pl.los_db);
  return pl;
}

double los_probability(RadioModel model, double d2d_m, double h_m) {
  return AerialChannel(model, h_m, 1e9).los_probability(d2d_m);
}

double path_loss_los_db(RadioModel model, double d3d_m, double h_m, double carrier_hz) {
  return AerialChannel(model, h_m, carrier_hz).path_losses_db(d3d_m).los_db;
}

double path_loss_nlos_db(RadioModel model, double d3d_m, double h_m, double carrier_hz) {
  return AerialChannel(model, h_m, carrier_hz).path_losses_db(d3d_m).nlos_db;
}

double shadow_fading_los_db(RadioModel model, double h_m) {
  return AerialChannel(model, h_m, 1e9).sigma_los_db();
}

double shadow_fading_nlos_db(RadioModel model, double h_m) {
  return AerialChannel(model, h_m, 1e9).sigma_nlos_db();
}

double q_function(double x) { return 0.5 * std::erfc(x / std::numbers::sqrt2); }

namespace {
// P(PL + X ≤ PL_max), X ~ N(0, σ²): Q((PL − PL_max)/σ); a step without shadowing.
double within_budget(double pl_db, double sigma_db, double pl_max_db) {
  if (!(sigma_db > 0.0)) return pl_db <= pl_max_db ? 1.0 : 0.0;
  return q_function((pl_db - pl_max_db) / sigma_db);
}
}  // namespace

double coverage_probability(const LinkStats& link, double pl_max_db) {
  const double los = within_budget(link.pl_los_db, link.sigma_los_db, pl_max_db);
  if (link.p_los >= 1.0) return los;
  const double nlos = within_budget(link.pl_nlos_db, link.sigma_nlos_db, pl_max_db);
  return link.p_los * los + (1.0 - link.p_los) * nlos;
}

double mean_received_power_mw(const LinkStats& link, double tx_power_dbm) {
  // 10^(x/10) as exp(x·ln(10)/10): the same number to rounding, cheaper than pow.
  constexpr double kDbToNepers = std::numbers::ln10 / 10.0;
  const double eirp_dbm = tx_power_dbm + link.gain_db;
  const double los_mw = std::exp((eirp_dbm - link.pl_los_db) * kDbToNepers);
  if (link.p_los >= 1.0) return los_mw;
  const double nlos_mw = std::exp((eirp_dbm - link.pl_nlos_db) * kDbToNepers);
  return link.p_los * los_mw + (1.0 - link.p_los) * nlos_mw;
}

}  // namespace uavplan::channel
