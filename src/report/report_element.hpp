// Report sections of the element tests: pull-out (monotonic and cyclic) and direct shear.
#pragma once

#include "report/report_html.hpp"
#include "report/report_run_data.hpp"

namespace aspi::report {

/// Main numbers (aspi against the measured values) and the plots of a pull-out: force per length
/// against displacement, stress path with the peak and critical envelopes, contact pressure
/// around the pipe at key displacements (polar), settlement; for cyclic runs the per-cycle
/// loading and unloading peaks and the degradation curve T_k/T_1.
void add_pullout_sections(const RunData& run, ReportHtml& page);

/// Main numbers and the plots of a direct shear: shear stress and normal displacement against
/// slip, stress path with the envelopes, void ratio of the band.
void add_direct_shear_sections(const RunData& run, ReportHtml& page);

}  // namespace aspi::report
