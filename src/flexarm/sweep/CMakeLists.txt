# Parameter sweeps: grids and Monte Carlo draws over scenario keys, sharded and resumable.
flexarm_add_concern(sweep SOURCES sweep.cpp DEPENDS flexarm_pipeline flexarm_io
                    PRIVATE_DEPENDS yaml-cpp)
