# Render farms: docs/rendering.md's Slurm job array, read from the document, submitted to a
# one-node Slurm that the test starts as root (munged, slurmctld, slurmd: slurm_cluster.hpp).
# Skipped, with the reason, where that cannot start. Release tree only:
# it checks the document's job, whose program the other tests sanitize.
# crystals_core: slurm_cluster.hpp's NonMovable.
crystals_add_gtest(farm_slurm_test SOURCES slurm_test.cpp slurm_cluster.cpp
                   LIBS crystals_doc_examples crystals_test_process crystals_core RUNS crystals
                   DEFINITIONS CRYSTALS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                   LABELS farm COST 14 TIMEOUT 300
                   PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
