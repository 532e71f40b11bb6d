#!/usr/bin/env bash
# End-to-end checks of the voxscope executable: exit status and the one-line error contract
# (contracts section 4). Usage: executable_test.sh path/to/voxscope
set -u
voxscope=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

expect_error() {  # description, then the arguments
    local what=$1
    shift
    "$voxscope" "$@" >"$scratch/out" 2>"$scratch/err"
    local status=$?
    local lines
    lines=$(wc -l <"$scratch/err")
    if [[ $status -ne 1 || $lines -ne 1 || -s $scratch/out ]]; then
        echo "FAIL $what: status $status, $lines stderr lines, stdout $(wc -c <"$scratch/out") bytes"
        cat "$scratch/err"
        failures=$((failures + 1))
    else
        echo "ok   $what: $(cat "$scratch/err")"
    fi
}

expect_json() {  # description, then the arguments
    local what=$1
    shift
    if "$voxscope" "$@" >"$scratch/out" 2>"$scratch/err" && grep -q '^{"bits":' "$scratch/out" &&
        [[ ! -s $scratch/err ]]; then
        echo "ok   $what"
    else
        echo "FAIL $what"
        cat "$scratch/out" "$scratch/err"
        failures=$((failures + 1))
    fi
}

printf '2 2 2\n1 1 1\n\x01\x02\x03' >"$scratch/short.raw"
mkdir "$scratch/folder.raw"

expect_json "info on the Shepp-Logan phantom" info phantom:shepp-logan:16
expect_json "info on the Marschner-Lobb phantom" info phantom:marschner-lobb
expect_error "missing file" info "$scratch/missing.raw"
expect_error "short payload" info "$scratch/short.raw"
expect_error "directory" info "$scratch/folder.raw"
expect_error "unknown phantom" info phantom:teapot
expect_error "bad phantom size" info phantom:shepp-logan:1
expect_error "no file for info" info
expect_error "unknown option" info --frobnicate phantom:shepp-logan

# Without OpenGL 3.3 (Mesa made to offer 3.0), render takes the fast CPU renderer and says so
# in one line: the same PNG as --renderer cpu, byte for byte.
if MESA_GL_VERSION_OVERRIDE=3.0 "$voxscope" render phantom:shepp-logan:16 --size 40x30 \
    -o "$scratch/fallback.png" 2>"$scratch/err" &&
    "$voxscope" render phantom:shepp-logan:16 --size 40x30 --renderer cpu \
        -o "$scratch/cpu.png" 2>/dev/null &&
    [[ $(wc -l <"$scratch/err") -eq 1 ]] && grep -q "rendered with the fast CPU renderer" "$scratch/err" &&
    cmp -s "$scratch/fallback.png" "$scratch/cpu.png"; then
    echo "ok   render without OpenGL 3.3: $(cat "$scratch/err")"
else
    echo "FAIL render without OpenGL 3.3"
    cat "$scratch/err"
    failures=$((failures + 1))
fi

# The application says in one line why it cannot start, instead of Qt aborting (SIGABRT).
expect_error "a mistyped command" rendr phantom:shepp-logan:16
expect_error "a missing file for the application" "$scratch/missing.raw"
printf 'not a volume' >"$scratch/present.raw"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$voxscope" "$scratch/present.raw" \
    >"$scratch/out" 2>"$scratch/err"
if [[ $? -eq 1 && $(wc -l <"$scratch/err") -eq 1 ]] && grep -q "no display" "$scratch/err"; then
    echo "ok   the application without a display: $(cat "$scratch/err")"
else
    echo "FAIL the application without a display"
    cat "$scratch/err"
    failures=$((failures + 1))
fi

echo "$((13 - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
