#pragma once
// `testbed backends`: the HAL backends a scenario's devices can name, with their sections' keys.
namespace testbed::app {

int backends_command();

}  // namespace testbed::app
