// Report sections of a pipeline run: main numbers, strain checks and the plots along the pipe.
#pragma once

#include "report/report_html.hpp"
#include "report/report_run_data.hpp"

namespace aspi::report {

/// Main numbers (envelopes with where and when, end displacements, cyclic response), the strain
/// checks with utilisation, and the plots: axial force, axial strain and axial displacement along
/// the chainage at the steps of profiles.csv (at most six of them) with the run's envelopes
/// (envelopes.csv), lateral and vertical displacement where there is any, the ground-movement
/// profile, the utilisation of the strain limits along the pipe, the extremes against the step
/// (history.csv) and, for cycles, per-cycle peaks of strain and force and the end displacement
/// and walking against the cycle.
void add_pipeline_sections(const RunData& run, ReportHtml& page);

}  // namespace aspi::report
