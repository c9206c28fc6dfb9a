# Tests of the studies: the shipped manifests and the paper's values agree with each other, and
# the comparison with the paper states what the physics and the shaper designs give.
flexarm_add_tests(studies SOURCES studies_test.cpp modal_tables_test.cpp DEPENDS flexarm_studies nlohmann_json::nlohmann_json)
