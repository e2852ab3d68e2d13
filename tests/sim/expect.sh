#!/bin/sh
# expect.sh CODE REGEX CMD...: runs CMD, passes when it exits with CODE and its
# combined output matches the extended REGEX.
code=$1 regex=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out" | tail -n 20
if [ "$rc" -ne "$code" ]; then echo "expect.sh: exit status $rc, expected $code" >&2; exit 1; fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then echo "expect.sh: output does not match /$regex/" >&2; exit 1; fi
exit 0
