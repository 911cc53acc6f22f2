#pragma once
// `testbed force-study`: seed 2's whole evaluation in one command, in sim (study/force_study.h
// does the work; this prints it).
#include "study/force_study.h"

namespace testbed::app {

using study::ForceStudyRequest;

int force_study_command(const ForceStudyRequest& request);

}  // namespace testbed::app
