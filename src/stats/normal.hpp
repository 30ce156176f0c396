// The standard normal distribution functions the likelihood-ratio tests and lognormal fit need.
#pragma once

namespace rainslide::stats {

// Phi(z) = P(Z <= z), Z ~ N(0, 1).
double normal_cdf(double z);
// log(1 - Phi(z)), accurate far into the upper tail where 1 - Phi(z) underflows (z > ~37).
double normal_log_survival(double z);
// Two-sided p-value P(|Z| >= |z|) = erfc(|z| / sqrt 2).
double normal_two_sided_p(double z);

}  // namespace rainslide::stats
