#!/bin/sh
# expect.sh CODE REGEX CMD...: runs CMD, passes when it exits with CODE and its
# combined output matches the extended REGEX (and, with EXPECT_MAX_S set, when
# it took at most that many seconds).
code=$1 regex=$2
shift 2
start=$(date +%s%N)
out=$("$@" 2>&1)
rc=$?
ms=$(( ($(date +%s%N) - start) / 1000000 ))
printf '%s\n' "$out" | tail -n 20
if [ "$rc" -ne "$code" ]; then echo "expect.sh: exit status $rc, expected $code" >&2; exit 1; fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then echo "expect.sh: output does not match /$regex/" >&2; exit 1; fi
if [ -n "${EXPECT_MAX_S:-}" ] && [ "$ms" -gt $((EXPECT_MAX_S * 1000)) ]; then
  echo "expect.sh: took $ms ms, more than $EXPECT_MAX_S s" >&2
  exit 1
fi
exit 0
