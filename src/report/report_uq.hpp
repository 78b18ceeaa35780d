// The report of a probabilistic study (`aspi uq --out DIR`): distributions, inputs, convergence.
#pragma once

#include <filesystem>
#include <string>

namespace aspi::report {

/// True when `dir` holds a finished study: a summary.json of kind "uq_study".
bool is_uq_directory(const std::filesystem::path& dir);

/// The page of a finished study from DIR/summary.json and DIR/samples.csv (docs/uq.md,
/// "Report"): tables of the quantities and exceedance probabilities; histograms and empirical
/// CDFs of the largest tensile and compressive strains with the study's strain limits marked;
/// a tornado of the inputs' rank correlations with the governing strain and scatters of the
/// strongest inputs; the exceedance probability against the number of samples with its Wilson
/// interval; the Sobol indices with their bootstrap intervals when the study computed them.
/// core::InputError when a file is missing or malformed.
std::string uq_report_html(const std::filesystem::path& dir);

}  // namespace aspi::report
