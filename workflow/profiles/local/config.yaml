# Snakemake 7 profile: the workflow on this machine, all cores. From the repository root:
#     snakemake --profile workflow/profiles/local                       # the quick sweep
#     snakemake --profile workflow/profiles/local --config profile=full
cores: all
keep-going: true
rerun-incomplete: true
printshellcmds: true
