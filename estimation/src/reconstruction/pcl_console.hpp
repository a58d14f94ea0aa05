// PCL's console: PCL writes its own diagnostics to stdout and stderr (pcl::console), among them
// ICP's "Not enough correspondences found. Relax your threshold parameters." whenever two
// patches do not overlap. That is an expected outcome here, and PatchRegistration reports it
// itself (RegistrationResult's status and reason), so the message only confuses the user of
// the library or of `tactex reconstruct`.
#pragma once

namespace tactex::estimation::detail {

// Turns PCL's console off for the process (pcl::console::L_ALWAYS: errors, warnings and
// information are dropped), once; later calls do nothing. Leaves PCL's setting alone when the
// environment sets PCL_VERBOSITY_LEVEL (PCL's own switch, for debugging PCL). Thread-safe.
void quietPclConsole();

}  // namespace tactex::estimation::detail
