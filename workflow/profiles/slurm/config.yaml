# Snakemake 7 profile: every shard of the sweep a Slurm job (sbatch), the rest on the submitting machine.
# From the repository root, on a machine that can call sbatch, with the repository on a file system the nodes
# share and Debian's snakemake and python3-yaml on the nodes:
#     snakemake --profile workflow/profiles/slurm --config profile=full
# Set the partition below to one of your cluster's (sinfo -s). A shard's time (min) and memory (MB) come from
# the rule's resources (the sweep's limits times the shard's runs); Slurm's output goes to out/workflow/slurm/.
cluster: >-
  mkdir -p out/workflow/slurm &&
  sbatch --parsable
  --partition={resources.partition}
  --time={resources.runtime}
  --mem={resources.mem_mb}
  --cpus-per-task={threads}
  --job-name=anthroplan.{rule}.{jobid}
  --output=out/workflow/slurm/{rule}.{jobid}.%j.log
cluster-cancel: scancel
default-resources:
  - partition=main
  - runtime=60
  - mem_mb=2000
jobs: 200
local-cores: 2
max-jobs-per-second: 5
latency-wait: 120
restart-times: 2
keep-going: true
rerun-incomplete: true
printshellcmds: true
