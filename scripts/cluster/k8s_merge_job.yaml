# The merge step of k8s_indexed_job.yaml: `testbed merge RESULTS/shards/0..SHARDS-1 --out RESULTS/merged`, applied
# once the indexed job has ended (README.md). It exits 2 naming the missing seed when a shard did not finish.
# tests/scenarios/cluster_slurm_test.sh runs this container's command (args) on the shards it made.
apiVersion: batch/v1
kind: Job
metadata:
  name: testbed-merge
spec:
  backoffLimit: 0  # bad input (a missing seed) stays bad on a retry
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: testbed:latest
          workingDir: /testbed
          env:
            - {name: TESTBED, value: /testbed/build/testbed}
            - {name: SHARDS, value: "4"}  # = the indexed job's completions
            - {name: RESULTS, value: /results}
          # The shard folders by index (not a glob: 10 sorts after 9); one never made is left out, so merge names
          # its first seed.
          command: ["/bin/sh", "-c"]
          args:
            - >-
              dirs=""; k=0;
              while [ "$k" -lt "$SHARDS" ]; do
                if [ -d "$RESULTS/shards/$k" ]; then dirs="$dirs $RESULTS/shards/$k"; fi; k=$((k + 1));
              done;
              exec "$TESTBED" merge $dirs --out "$RESULTS/merged"
          resources:
            requests: {cpu: "1", memory: 2Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: testbed-results
