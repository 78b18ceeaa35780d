# uq: sampling designs, marginals, Gaussian copula, random fields, Sobol indices, exceedance statistics.
aspi_module(NAME uq PUBLIC_DEPS aspi::core aspi::io Eigen3::Eigen)
