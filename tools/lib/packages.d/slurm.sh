# Slurm campaign (tools/slurm, docs/SLURM.md, tests/integration/slurm): the
# single-node Slurm of the integration test (slurmctld + slurmd, munge) and
# GNU parallel for tools/slurm/local-shards.sh.
PECMAN_PACKAGES+=(slurm-wlm munge parallel)
