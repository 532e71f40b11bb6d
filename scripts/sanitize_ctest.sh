#!/bin/bash
# ctest for `make sanitize`: every test under ASan, LSan and UBSan, where one known flake of the
# sanitizer itself is run again, once. LeakSanitizer's stop-the-world tracer sometimes crashes at
# process exit, after the test has passed ("Tracer caught signal 11 ... LeakSanitizer has
# encountered a fatal error", google/sanitizers#1353); seen here on 2 of 206 tests in one CI run
# on a loaded machine, never again in 18 runs of those tests. That is not a leak report: a test
# whose log shows it is run a second time, and must pass then. Any other failure fails at once.
# Usage: sanitize_ctest.sh BUILD_DIR [ctest options]
set -u
build=$1
shift
if ctest --test-dir "$build" --output-on-failure "$@"; then
    exit 0
fi
temporary="$build/Testing/Temporary"
log="$temporary/LastTest.log"
failed=()
while IFS=: read -r _ name; do
    failed+=("$name")
done <"$temporary/LastTestsFailed.log"
for name in "${failed[@]}"; do
    # The test's own part of the log: from its "Testing: NAME" line to its "end time" line.
    output=$(awk -v name="$name" '
        index($0, "Testing: " name) && substr($0, length($0) - length(name) + 1) == name { on = 1 }
        on { print }
        on && index($0, "\"" name "\" end time") { exit }' "$log")
    if ! grep -q "LeakSanitizer has encountered a fatal error" <<<"$output" ||
        ! grep -q "Tracer caught signal" <<<"$output"; then
        echo "sanitize: $name failed, and not by the LeakSanitizer tracer's crash: no rerun"
        exit 1
    fi
done
echo "sanitize: LeakSanitizer's tracer crashed at exit in: ${failed[*]}; running them once more"
# Exact names, as one regular expression.
pattern=$(printf '^%s$|' "${failed[@]}" | sed 's/[][().*+?{}]/\\&/g; s/|$//')
exec ctest --test-dir "$build" --output-on-failure -R "$pattern"
