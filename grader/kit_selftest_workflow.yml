# The check on your pushes (docs/students/README.md): on every push and pull request, GitHub Actions
# installs the kit's Debian packages and builds it (./setup.sh --no-demo, in Debian 12 as the
# course uses), then runs the public self-test of each assignment, one job per assignment:
# build/bin/grader selftest <assignment>. A failing public test fails that assignment's job; its
# report.html is kept as the job's artifact either way. Your grade comes from the course's grader
# with its hidden tests, not from this check.
name: selftest
on:
  push:
  pull_request:
  workflow_dispatch:
jobs:
  selftest:
    name: selftest ${{ matrix.assignment }}
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    strategy:
      fail-fast: false
      matrix:
        assignment: [KIT_ASSIGNMENTS]
    steps:
      - uses: actions/checkout@v4
      - name: Install the Debian packages and build (setup.sh)
        run: ./setup.sh --no-demo
      - name: grader selftest ${{ matrix.assignment }}
        run: build/bin/grader selftest ${{ matrix.assignment }} --out selftest/${{ matrix.assignment }}
      - name: Keep report.html
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: selftest-${{ matrix.assignment }}
          path: selftest/${{ matrix.assignment }}/report.html
          if-no-files-found: warn
