# Snakemake 7 profile for a SLURM cluster: copy this folder, adapt the sbatch line (partition,
# account, QOS), and run from the repository root:
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --config dir=meshes/ out=batch-out
# Each job asks for the threads, memory and time the workflow estimates from its mesh's face count
# (config/config.yaml: resources); a job the scheduler kills is submitted again (retries) with
# that much more of both. Job logs: .snakemake/slurm-logs/JOBID.log.
cluster: "mkdir -p .snakemake/slurm-logs && sbatch --parsable --job-name=lq-{rule}-{wildcards.name} --cpus-per-task={threads} --mem={resources.mem_mb} --time={resources.runtime} --output=.snakemake/slurm-logs/%j.log"
cluster-status: "slurm-status"
cluster-cancel: "scancel"
jobs: 100
retries: 2
latency-wait: 30
max-status-checks-per-second: 2
local-cores: 1
printshellcmds: false
keep-going: true
rerun-incomplete: true
