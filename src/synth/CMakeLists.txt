# The virtual tunnel: writes a tunnel campaign from a truth model (docs/synth.md).
sitfly_add_stage(synth
  SOURCES truth.cpp spec_reader.cpp calibration.cpp tunnel.cpp writer.cpp synth.cpp
  DEPS sitfly_common tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen)
