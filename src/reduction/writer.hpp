// The outputs of `sitfly reduce` (contracts 1 and 2; user documentation:
// docs/reduction.md):
//
//   OUT_DIR/coefficients.csv  one row per reduced point: the contract columns
//       configuration,run,point,alpha_set_deg,alpha_deg,beta_deg,q_Pa,q_corr_Pa,V_mps,Re,n,
//       Cx,Cy,Cz,Cl,Cm,Cn,u_Cx,u_Cy,u_Cz,u_Cl,u_Cm,u_Cn,eps_sb,eps_wb,dalpha_deg,dCx_lift
//     then uA_Cx..uA_Cn (empty for single-sample points), uB_Cx..uB_Cn, flags,
//     nu_Cx..nu_Cn (Welch-Satterthwaite effective degrees of freedom of u, GUM G.4.1;
//     empty when infinite, i.e. Type B only) and U95_Cx..U95_Cn (expanded uncertainty
//     t_0.975(nu) u at 95 % coverage, GUM G.4.1); see reduction/statistics.hpp.
//   OUT_DIR/reduction.json    "campaign" block, provenance (tool, version, SHA-256 of
//     every input file, settings in force), counts, per-run reports with zero drift per
//     channel, rejections by rule, and every diagnostic.
//
// Both files are written through an OutputSet: each is whole or absent. Numbers in the
// CSV use format_double (shortest round trip), so the same inputs give the same bytes.
#pragma once

#include <filesystem>
#include <string>

#include "campaign/campaign.hpp"
#include "common/json.hpp"
#include "reduction/reduce.hpp"

namespace sitfly::reduction {

/// The header line of coefficients.csv (without newline).
std::string coefficients_csv_header();
/// The whole coefficients.csv text.
std::string coefficients_csv(const Result& result);
/// The reduction.json document; inputs the reduction did not read whole (manifest,
/// calibration, rejected runs) are hashed here, the others carry RunReport::file_sha256.
Json reduction_json(const campaign::Campaign& campaign, const Result& result,
                    const Options& options);
/// Write both files into `out_dir` (created if needed), together or not at all.
void write_outputs(const campaign::Campaign& campaign, const Result& result, const Options& options,
                   const std::filesystem::path& out_dir);

}  // namespace sitfly::reduction
