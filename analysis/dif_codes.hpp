#pragma once
// Dynamic increase factors of the design codes (docs/model.md section 9):
// CEB-FIP Model Code 1990 and fib Model Code 2010, compression and tension, plus the Malvar & Ross
// (1998) tensile law that is widely used instead of MC1990's. Strain rates in 1/s (magnitudes), f_cm
// in Pa. The strain-rate form of MC1990 is used (exponent 1.026 alpha_s, continuous at 30 1/s), not
// the stress-rate form some scripts apply to strain rate (0.6-0.8 % lower). Both Model Codes stop at
// 300 1/s: a value above is an extrapolation of the last branch, and `code_extrapolated` says so.
#include <string>

#include "run/measurement.hpp"  // LoadKind

namespace kolsky {

enum class DifCode { mc1990, mc2010, malvar_ross };

double mc1990_compression_dif(double rate_per_s, double f_cm_Pa);
double mc1990_tension_dif(double rate_per_s, double f_cm_Pa);
double mc2010_compression_dif(double rate_per_s);
double mc2010_tension_dif(double rate_per_s);
double malvar_ross_tension_dif(double rate_per_s, double f_cm_Pa);

// One entry point for tables and figures; Malvar & Ross exists in tension only (compression throws).
double code_dif(DifCode code, LoadKind kind, double rate_per_s, double f_cm_Pa);
constexpr double kCodeRateLimit_per_s = 300.0;  // both Model Codes' upper limit of validity
inline bool code_extrapolated(double rate_per_s) { return rate_per_s > kCodeRateLimit_per_s; }
std::string code_name(DifCode code, LoadKind kind);  // e.g. "fib MC2010 compression"

}  // namespace kolsky
