#!/bin/bash
# A Slurm job array that audits one list of solution files in N shards, one
# shard per array task; merge the shards' JSON Lines afterwards (README.md,
# "Many files at once"). Submit from the repository's root:
#
#   sbatch --array=1-N --export=ALL,OCPAUDIT=build/app/ocpaudit,LIST=files.txt,OUT=shards,SHARDS=N \
#          docs/slurm/ocpaudit_array.sbatch
#
# Every task reads the same LIST and keeps the files at positions K-1, K-1+N, ...
# (--shard K/N, K = SLURM_ARRAY_TASK_ID), so the tasks audit each file exactly
# once. A task's exit status is its shard's worst verdict (0 pass, 1 a check
# failed or was inconclusive, 2 a bad file); Slurm records it per task.
#SBATCH --job-name=ocpaudit
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out

set -u
: "${OCPAUDIT:?the ocpaudit executable}" "${LIST:?the file list}" "${OUT:?the directory for the shards}"
: "${SHARDS:?the number of array tasks}" "${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}"
mkdir -p "$OUT"
exec "$OCPAUDIT" check --files-from "$LIST" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" \
    -j "${SLURM_CPUS_PER_TASK:-1}" ${CASE:+--case "$CASE"} \
    --jsonl "$OUT/shard_${SLURM_ARRAY_TASK_ID}_of_${SHARDS}.jsonl"
