#!/usr/bin/env bash
# The README's steps on a really fresh Debian 12, as a newcomer takes them.
#
#   sudo scripts/fresh-debian-check.sh [ROOT]
#
# Builds a minimal bookworm root with `debootstrap --variant=minbase` in ROOT (default:
# fresh-debian-root beside the checkout; never /tmp, never inside the checkout), with
# this machine's apt sources and settings, and there, as root:
#   1. the README's prerequisites: apt-get update && apt-get install -y git make;
#   2. `git clone` of this checkout's committed HEAD (a bundle of it), the course's cat
#      copied to ../shared/tp-cat beside the clone when this machine has it
#      ($SKINLAB_TP_CAT or ../shared/tp-cat), then `make test`;
#   3. a second clone with nothing beside it (a user who cloned the project alone),
#      then `make test` again: the course's tests are reported skipped.
# Each run's ctest summary is printed; the whole output of each is kept in ROOT/root/.
# /proc, /sys, /dev (with /dev/pts and /dev/shm) are mounted for the builds and
# unmounted on every way out; nothing is deleted while a mount remains below ROOT.
# ROOT is removed at the end unless --keep is given. Downloads a few hundred MB and
# takes about half an hour on two cores; not part of CI.
set -euo pipefail

keep=false
args=()
for a in "$@"; do
  case $a in
    --keep) keep=true ;;
    -h | --help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$a") ;;
  esac
done

repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
root=${args[0]:-$(cd "$repo/.." && pwd)/fresh-debian-root}
root=$(realpath -m "$root")
say() { echo "fresh-debian-check: $*"; }
die() { say "$*" >&2; exit 1; }

[[ $(id -u) -eq 0 ]] || die "run as root (debootstrap, chroot and mount need it)"
command -v debootstrap >/dev/null || die "debootstrap is not installed (apt-get install debootstrap)"
case $root/ in
  /tmp/* | "$repo"/*) die "ROOT $root: not under /tmp nor inside the checkout" ;;
  / | /usr/* | /etc/* | /home/ | /root/) die "ROOT $root: choose a folder of its own" ;;
esac

# Mount points at or below ROOT, deepest first, from the kernel's own table
# (`findmnt -R` on a folder that is not itself a mount point prints nothing).
mounts_below() {
  awk -v r="$root" '{ gsub(/\\040/, " ", $2); if ($2 == r || index($2, r "/") == 1) print $2 }' /proc/self/mounts |
    sort -r
}

processes_in_root() {
  local p
  for p in /proc/[0-9]*; do
    if [[ $(readlink "$p/root" 2>/dev/null) == "$root" ]]; then echo "${p#/proc/}"; fi
  done
}

unmount_all() {
  local m _
  # Processes still running in the root (a build, a test's Xvfb) would keep /dev busy;
  # they are this script's own (nothing else runs in its root).
  for _ in 1 2 3 4 5; do
    [[ -z $(processes_in_root) ]] && break
    processes_in_root | xargs -r kill -KILL 2>/dev/null || true
    sleep 1
  done
  for _ in 1 2 3; do
    while read -r m; do
      umount "$m" 2>/dev/null || true
    done < <(mounts_below)
    [[ -z $(mounts_below) ]] && return 0
    sleep 1
  done
  say "could not unmount: $(mounts_below | tr '\n' ' ')" >&2
  return 1
}

remove_root() {
  if [[ -n $(mounts_below) ]]; then
    say "refusing to delete $root: still mounted below it: $(mounts_below | tr '\n' ' ')" >&2
    return 1
  fi
  rm -rf --one-file-system "$root"
}

# COMMAND... run in the background and waited for: a signal to this script is then
# handled at once (bash runs a trap between commands, and `wait` is one it interrupts),
# and finish stops the command before it unmounts anything.
child=
background() {
  local rc=0
  "$@" &
  child=$!
  wait "$child" || rc=$?
  child=
  return "$rc"
}

finish() {
  local status=$? _
  trap - EXIT INT TERM
  if [[ -n $child ]]; then  # running (not yet a zombie): asked to stop, then made to
    kill -TERM "$child" 2>/dev/null || true
    for _ in 1 2 3 4 5 6 7 8 9 10; do
      [[ $(awk '{ print $3 }' "/proc/$child/stat" 2>/dev/null) =~ ^[^Z]$ ]] || break
      sleep 1
    done
    kill -KILL "$child" 2>/dev/null || true
    wait "$child" 2>/dev/null || true
  fi
  unmount_all || status=1
  if [[ $keep == false ]]; then
    rm -f "$root.debootstrap.log"
    if [[ -d $root ]]; then remove_root || status=1; fi
  fi
  exit "$status"
}
trap finish EXIT
trap 'exit 130' INT TERM

[[ -z $(git -C "$repo" status --porcelain --untracked-files=no) ]] ||
  say "note: the checkout has uncommitted changes; the check clones the committed HEAD only"
commit=$(git -C "$repo" rev-parse HEAD)

# This machine's Debian mirror, as its apt sources name it.
mirror=http://deb.debian.org/debian
if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
  mirror=$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/debian.sources)
elif [[ -f /etc/apt/sources.list ]]; then
  mirror=$(awk '$1 == "deb" && $3 ~ /^bookworm/ { print $2; exit }' /etc/apt/sources.list)
fi

tp_cat=${SKINLAB_TP_CAT:-$repo/../shared/tp-cat}
[[ -f $tp_cat/cat.obj ]] || tp_cat=""

if [[ -e $root ]]; then
  unmount_all
  remove_root
fi
say "debootstrap --variant=minbase bookworm $root $mirror"
background debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.debootstrap.log" 2>&1 ||
  { tail -20 "$root.debootstrap.log" >&2; die "debootstrap failed (log: $root.debootstrap.log)"; }
mv "$root.debootstrap.log" "$root/root/debootstrap.log"

# apt inside: this machine's sources and settings (proxies, snapshot dates), its DNS.
if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/"
  rm -f "$root/etc/apt/sources.list"
fi
cp -a /etc/apt/apt.conf.d/. "$root/etc/apt/apt.conf.d/"
cp -L /etc/resolv.conf "$root/etc/resolv.conf"

mount -t proc proc "$root/proc"
mount -t sysfs sysfs "$root/sys" 2>/dev/null || mount --bind /sys "$root/sys"
mount --bind /dev "$root/dev"
mount --make-rslave "$root/dev"  # what is mounted below it stays in the root
mount --bind /dev/pts "$root/dev/pts"
mount -t tmpfs -o mode=1777 shm "$root/dev/shm"

git -C "$repo" bundle create "$root/root/skinlab.bundle" HEAD 2> /dev/null
if [[ -n $tp_cat ]]; then
  mkdir -p "$root/root/with-data/shared"
  cp -r "$tp_cat" "$root/root/with-data/shared/tp-cat"
fi

# A clean login environment: nothing of this shell's (PATH, SKINLAB_*, CMAKE_*) goes in.
in_root() {
  background chroot "$root" /usr/bin/env -i HOME=/root USER=root LOGNAME=root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin bash -c "$1"
}

summary() {
  grep -E '^[0-9]+% tests passed|^The following tests|\((Skipped|Failed|Not Run|Timeout)\)$|^Total Test time|\*\*\* .*Error|^skinlab: the course' "$1" || true
}

say "the README's prerequisites: apt-get update && apt-get install -y git make"
in_root 'export DEBIAN_FRONTEND=noninteractive; apt-get update -q && apt-get install -y -q git make' \
  > "$root/root/prerequisites.log" 2>&1 || { tail -20 "$root/root/prerequisites.log"; die "the prerequisites failed"; }
in_root 'dpkg-query -W -f "\${Package}\n" | wc -l | xargs echo "packages installed before make:"'

status=0
run_make_test() {  # DIR LABEL
  local dir=$1 label=$2 log=$root/root/$2.log rc=0
  say "$label: git clone ($commit) into $dir, then make test"
  in_root "mkdir -p $(dirname "$dir") && git -c advice.detachedHead=false clone -q /root/skinlab.bundle $dir && cd $dir &&
           git log --oneline -1 && ls .. && make test" > "$log" 2>&1 || rc=$?
  say "$label: make test exited with status $rc; the ctest summary:"
  summary "$log" | sed 's/^/    /'
  grep -E '^skinlab: installing' "$log" | sed 's/^/    /' | cut -c1-160 || true
  ((rc == 0)) || status=1
}

if [[ -n $tp_cat ]]; then
  run_make_test /root/with-data/skinlab with-course-files
else
  say "no course's cat on this machine ($repo/../shared/tp-cat, \$SKINLAB_TP_CAT): the run with it is left out"
fi
run_make_test /root/alone/skinlab clone-alone
in_root 'echo "entries left in /tmp of the root after both runs: $(ls -A /tmp | wc -l)"; ls -A /tmp'

$keep && say "kept $root (logs in $root/root/)"
exit "$status"
