# ClusterFuzzLite code-change fuzzing: every pull request builds the fuzz targets
# (.clusterfuzzlite/Dockerfile + build.sh) with each sanitizer we use and fuzzes them
# for 10 minutes; a crash fails the check and is attached to the run
# (docs/fuzzing.md, "ClusterFuzzLite").
name: ClusterFuzzLite PR fuzzing
on:
  pull_request:
    paths:
      - '**'
permissions: read-all
jobs:
  PR:
    runs-on: ubuntu-latest
    concurrency:
      group: ${{ github.workflow }}-${{ matrix.sanitizer }}-${{ github.ref }}
      cancel-in-progress: true
    strategy:
      fail-fast: false
      matrix:
        sanitizer: [address, undefined]
    steps:
      - name: Build fuzzers (${{ matrix.sanitizer }})
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: c++
          github-token: ${{ secrets.GITHUB_TOKEN }}
          sanitizer: ${{ matrix.sanitizer }}
          # With a storage repository (see cflite_batch.yml) only the targets the
          # change reaches are fuzzed, starting from the batch runs' corpora:
          # storage-repo: https://${{ secrets.CFLITE_STORAGE_TOKEN }}@github.com/OWNER/cpm-fuzz-storage.git
          # storage-repo-branch: main
          # storage-repo-branch-coverage: gh-pages
      - name: Run fuzzers (${{ matrix.sanitizer }})
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: 600
          mode: 'code-change'
          sanitizer: ${{ matrix.sanitizer }}
          output-sarif: true
