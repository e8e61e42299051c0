"""Many pulls: the paper's matrix, its findings, experiments, report, status, restore, publish
and SLURM; imports tillage, lab and io. Within it, matrix and findings are read by experiments,
experiments by report, and all of them by runner, never the other way."""
