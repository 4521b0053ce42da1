// rptdem/kinetics/presets.hpp: the two RPT sets of the paper's Table 1 (theory §1.4).
// alpha and beta are computed from Eyring's parameters, not typed in.
#pragma once

#include "rptdem/kinetics/eyring.hpp"
#include "rptdem/kinetics/rpt_params.hpp"

namespace rptdem::presets {

/// Slate (Gutierrez-Ch et al. 2021; 2022): dF 100 kJ/mol, T 293 K, lambda 3e-10 m, n1 1e9 /N.
/// alpha = 5.44246e-15 m/s, beta = 37.07063.
inline eyring_params slate_eyring() { return {100e3, 293.0, 3e-10, 1e9}; }

/// Pseudo-rock (Gutierrez-Ch et al. 2023): dF 170 kJ/mol, T 293 K, lambda 2.8e-10 m,
/// n1 1e9 /N. alpha = 1.68312e-27 m/s, beta = 34.59925.
inline eyring_params pseudo_rock_eyring() { return {170e3, 293.0, 2.8e-10, 1e9}; }

inline rpt_params slate() { return make_rpt(slate_eyring()); }
inline rpt_params pseudo_rock() { return make_rpt(pseudo_rock_eyring()); }

}  // namespace rptdem::presets
