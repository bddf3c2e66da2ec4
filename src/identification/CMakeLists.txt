#Identification : Ceres fits, structure selection, model averaging, covariance, trim, file edges.
sitfly_add_stage(identification SOURCES fit.cpp selection.cpp averaging.cpp trim.cpp identify.cpp
                     io.cpp DEPS sitfly_aero Ceres::ceres)
