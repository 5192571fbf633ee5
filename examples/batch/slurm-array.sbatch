#!/usr/bin/env bash
# A Slurm job array over a manifest: task i of the array runs shard i of n, so the array's tasks together run every
# problem once. A resubmission skips the problems whose result.json exists (a preempted task resumes).
#
# Make the manifest once:   dexplan bench configs/suites/inhand-protocol.yaml --out $SCRATCH/protocol \
#                                 --write-manifest $SCRATCH/protocol/manifest.jsonl
# Submit:                   sbatch --array=0-49 examples/batch/slurm-array.sbatch $SCRATCH/protocol/manifest.jsonl
# Merge when all are done:  dexplan bench --report $SCRATCH/protocol/runs --out $SCRATCH/protocol
# (A Kubernetes indexed job does the same with --shard "$JOB_COMPLETION_INDEX/<completions>".)
#SBATCH --job-name=dexplan
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --output=dexplan-%A_%a.log
set -euo pipefail
manifest=${1:?usage: sbatch --array=0-N slurm-array.sbatch MANIFEST}
exec dexplan batch "$manifest" --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
