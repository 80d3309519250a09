# The seeds of one scenario as a Kubernetes Indexed Job: pod k (JOB_COMPLETION_INDEX, 0..completions-1) runs
# `testbed run SCENARIO --shard-from-env SHARDS` into RESULTS/shards/k on a shared volume; k8s_merge_job.yaml then
# merges the shards into RESULTS/merged. See scripts/cluster/README.md.
# Keep completions equal to SHARDS: a shard that no pod runs is a seed `testbed merge` reports missing (exit 2).
# tests/scenarios/cluster_slurm_test.sh runs this container's command (args) with JOB_COMPLETION_INDEX=k and
# checks that the merge equals one local run.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: testbed-results
spec:
  accessModes: [ReadWriteMany]  # every pod writes its own shard folder, the merge job reads them all
  resources:
    requests:
      storage: 20Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: testbed-shards
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8  # a retried pod resumes its shard folder: the seeds it finished are skipped
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          # An image with the repository at /testbed, built (scripts/setup.sh) on Debian bookworm.
          image: testbed:latest
          workingDir: /testbed
          env:
            - {name: TESTBED, value: /testbed/build/testbed}
            - {name: SCENARIO, value: /testbed/scenarios/furniture/goal_distance_sweep.yaml}
            - {name: SHARDS, value: "4"}  # = completions
            - {name: RESULTS, value: /results}  # = the volume's mountPath
            - {name: TESTBED_OPTIONS, value: "--ci"}  # more `testbed run` options, split on spaces
          # The Job controller sets JOB_COMPLETION_INDEX in every pod; the shell names the shard folder with it.
          command: ["/bin/sh", "-c"]
          args:
            - exec "$TESTBED" run "$SCENARIO" --shard-from-env "$SHARDS" --out "$RESULTS/shards/$JOB_COMPLETION_INDEX" $TESTBED_OPTIONS
          resources:
            requests: {cpu: "1", memory: 2Gi}
            limits: {memory: 4Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: testbed-results
