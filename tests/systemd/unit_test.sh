#!/usr/bin/env bash
# Installs jointd into scratch DESTDIRs, as `cmake --install` does for real, and checks what
# systemd will see, with the default prefix (/usr/local) and with --prefix /usr:
#   * the unit, sysusers and tmpfiles snippets land where systemd looks;
#   * every path the unit names was installed by that same install: ExecStart= and
#     ExecStartPre= run the installed jointd, EnvironmentFile= is the installed defaults file
#     (under sysconfdir: /etc/default/jointd for /usr), Documentation= an installed file, the
#     robot file's directory is the one the tmpfiles snippet creates;
#   * `systemd-analyze verify` is clean on the installed tree (--root), and ExecStartPre's
#     `jointd --check-config` passes on a shipped robot file;
#   * `systemd-analyze security` rates the unit at most 2.0 (it was 6.0 before the hardening).
# Exit 77 (skipped) without systemd-analyze.
set -euo pipefail
build=$1
src=$(cd "$(dirname "$0")/../.." && pwd)
command -v systemd-analyze >/dev/null || { echo "SKIPPED: no systemd-analyze"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL ($prefix): $*"; exit 1; }
key() { sed -n "s/^$1=//p" "$2" | head -1; }

check_prefix() {
  prefix=$1 sysconf=$2
  dest="$work/$(basename "$prefix")"
  DESTDIR="$dest" cmake --install "$build" --prefix "$prefix" >/dev/null
  local unit="$dest$prefix/lib/systemd/system/jointd.service"
  for f in "$prefix/bin/jointd" "$prefix/bin/jointctl" "$prefix/lib/systemd/system/jointd.service" \
           "$prefix/lib/sysusers.d/jointd.conf" "$prefix/lib/tmpfiles.d/jointd.conf" \
           "$prefix/share/jointd/robots/puma560.yaml" "$sysconf/default/jointd" \
           "$prefix/share/doc/jointd/LICENSE"; do
    [ -e "$dest$f" ] || fail "not installed: $f"
  done
  [ -e "$dest$prefix/share/jointd/jointd.default" ] && fail "defaults file still under share/"
  # Every path the unit names is one this install put there.
  local exe pre env doc
  exe=$(key ExecStart "$unit" | cut -d' ' -f1)
  pre=$(key ExecStartPre "$unit")
  env=$(key EnvironmentFile "$unit" | sed 's/^-//')
  doc=$(key Documentation "$unit" | sed 's#^file://##')
  [ "$exe" = "$prefix/bin/jointd" ] || fail "ExecStart runs $exe, installed is $prefix/bin/jointd"
  [ -x "$dest$exe" ] || fail "ExecStart $exe not installed"
  [ "${pre%% *}" = "$exe" ] || fail "ExecStartPre runs ${pre%% *}"
  [ "$env" = "$sysconf/default/jointd" ] || fail "EnvironmentFile=$env, not $sysconf/default/jointd"
  [ -f "$dest$doc" ] || fail "Documentation= names $doc, which is not installed"
  grep -q "JOINTD_ARGS=" "$dest$env" || fail "the defaults file has no JOINTD_ARGS"
  grep -q "^d $sysconf/jointd " "$dest$prefix/lib/tmpfiles.d/jointd.conf" ||
    fail "tmpfiles does not create $sysconf/jointd"
  grep -q -- "--config $sysconf/jointd/robot.yaml" <<<"$pre" || fail "robot file not in $sysconf/jointd"
  grep -q '^u jointd ' "$dest$prefix/lib/sysusers.d/jointd.conf" || fail "no jointd user"
  # DDS Security from $sysconf/jointd/security when present, in both ExecStartPre and ExecStart.
  local sec="--security-if-present $sysconf/jointd/security"
  grep -q -- "$sec" <<<"$pre" || fail "ExecStartPre does not pass $sec"
  grep -q -- "$sec" <<<"$(key ExecStart "$unit")" || fail "ExecStart does not pass $sec"
  grep -q "jointd/security" "$dest$env" || fail "the defaults file does not document the security directory"
  grep -q '^Type=notify' "$unit" && grep -q '^WatchdogSec=' "$unit" || fail "unit lost Type=notify/WatchdogSec"
  # verify on the installed tree: the unit as systemd would load it from there.
  local out
  out=$(systemd-analyze verify --root="$dest" "$prefix/lib/systemd/system/jointd.service" 2>&1 |
        grep -v -e "sysinit.target" -e "Unit .* not found" -e "Failed to create" || true)
  [ -z "$out" ] || { echo "$out"; fail "systemd-analyze verify"; }
  # ExecStartPre really passes on a shipped robot file, run from the installed binary.
  "$dest$exe" --check-config --config "$dest$prefix/share/jointd/robots/puma560.yaml" >/dev/null ||
    fail "ExecStartPre's --check-config fails on puma560.yaml"
  # The mode ExecStartPre reports: unsecured without the directory, secured with one.
  "$dest$exe" --check-config --config "$dest$prefix/share/jointd/robots/puma560.yaml" \
    --security-if-present "$dest$sysconf/jointd/security" | grep -q "security: unsecured" ||
    fail "--check-config without $sysconf/jointd/security does not say unsecured"
  mkdir -p "$dest$sysconf/jointd"
  bash "$src/scripts/security-init.sh" "$work/pki" >/dev/null
  cp -r "$work/pki/jointd" "$dest$sysconf/jointd/security"
  "$dest$exe" --check-config --config "$dest$prefix/share/jointd/robots/puma560.yaml" \
    --security-if-present "$dest$sysconf/jointd/security" | grep -q "security: secured with" ||
    fail "--check-config with $sysconf/jointd/security does not say secured"
  chmod 644 "$dest$sysconf/jointd/security/key.pem"
  if "$dest$exe" --check-config --config "$dest$prefix/share/jointd/robots/puma560.yaml" \
      --security-if-present "$dest$sysconf/jointd/security" >/dev/null 2>"$work/err"; then
    fail "a key readable by others passed --check-config"
  fi
  grep -q "key.pem: the private key is readable" "$work/err" || fail "the open key is not named"
  local score
  score=$(systemd-analyze security --offline=true "$unit" 2>&1 | sed -n 's/.*Overall exposure level for .*: \([0-9.]*\) .*/\1/p')
  echo "$prefix: systemd-analyze security $score"
  systemd-analyze security --offline=true --threshold=20 "$unit" >/dev/null 2>&1 ||
    fail "security exposure $score above 2.0"
}

check_prefix /usr/local /usr/local/etc
check_prefix /usr /etc
echo "ok: both prefixes install a unit whose every path is installed; verify clean; security <= 2.0"
