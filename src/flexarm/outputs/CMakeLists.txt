# The outputs of a run's rows, declared once (name, unit, meaning) with their computations: the
# columns of timeseries.csv and what a digital controller's sensors can read.
flexarm_add_concern(outputs SOURCES outputs.cpp DEPENDS flexarm_dynamics)
