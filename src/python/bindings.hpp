// The parts of the Python module `sitfly._core`, one per stage bound (module.cpp calls
// them in this order: the types a later part returns are registered by an earlier one).
#pragma once

#include <pybind11/pybind11.h>

namespace sitfly::python {

void bind_common(pybind11::module_& m);          ///< Error, Diagnostic
void bind_reduction(pybind11::module_& m);       ///< Campaign, Reduction, read_campaign, reduce
void bind_aero(pybind11::module_& m);            ///< Model, load_model, coefficient evaluation
void bind_identification(pybind11::module_& m);  ///< identify
void bind_body(pybind11::module_& m);            ///< MassProperties, mass_properties, poses
void bind_jumplog(pybind11::module_& m);         ///< LogAnalysis, analyse_log
void bind_export(pybind11::module_& m);          ///< export tables
void bind_flight(pybind11::module_& m);          ///< simulate, validate, Monte Carlo, sweep

}  // namespace sitfly::python
