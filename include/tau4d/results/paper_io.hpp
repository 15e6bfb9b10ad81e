#pragma once
/// The text of the paper job (`tau4d paper`): Tables 1-2, the §4.3 quadrotor check and the §5
/// fixed-wing mission, as tables.txt holds them.
#include <string>

#include "tau4d/experiments/paper.hpp"

namespace tau4d {

/// Every table of the job. `mission_path` names the §5 scenario in the line that says the mission
/// was skipped (job.mission empty).
std::string paper_job_tables(const PaperJob& job, const std::string& mission_path);

}  // namespace tau4d
