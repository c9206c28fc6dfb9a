# Tests of the studies: the shipped manifests read, their columns are figures, and the modal
# tables state the classical frequencies.
flexarm_add_tests(studies SOURCES studies_test.cpp modal_tables_test.cpp DEPENDS flexarm_studies nlohmann_json::nlohmann_json)
