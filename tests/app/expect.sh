# The shell tests' assertions, sourced by cli.sh, resume.sh, sweep.sh and reliability.sh:
# the counters failures and passes, and a line "ok: ..." or "FAIL: ..." per check.
failures=0
passes=0
fail() {  # fail MESSAGE
  echo "FAIL: $*"
  failures=$((failures + 1))
}
check() {  # check DESCRIPTION -- test command...
  local what=$1
  shift 2
  if "$@"; then echo "ok: $what"; passes=$((passes + 1)); else fail "$what"; fi
}
expect() {  # expect STATUS PATTERN -- command...: its exit status, and a line matching PATTERN
  local want=$1 pattern=$2
  shift 3
  local out status
  out=$("$@" 2>&1 </dev/null)
  status=$?
  if [ "$status" -ne "$want" ] || ! grep -q -- "$pattern" <<<"$out"; then
    fail "$* -> status $status (want $want), output:"; echo "$out" | head -8
  else
    echo "ok: $* -> $status"
    passes=$((passes + 1))
  fi
}
