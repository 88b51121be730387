#!/usr/bin/env bash
# Make a run's DDS Security documents with the openssl command line (dds.security: on).
#
# usage: launch/security.sh RUN_DIR
#
# Reads RUN_DIR/config.yaml (swarm.robots) and RUN_DIR/run-id, and writes RUN_DIR/security/:
#   ca.pem                     the run's swarm CA: it issues every identity and signs every document
#   governance.p7s             every participant authenticates; every topic is read- and
#                              write-access-controlled; discovery, liveliness, RTPS messages and
#                              data are encrypted (AES-GCM)
#   NAME.pem, NAME.key         the certificate and private key of identity NAME:
#                              robot-0 .. robot-(N-1), world, monitor
#   NAME.permissions.p7s       what NAME may publish and subscribe, on which topics and partitions:
#     world    publishes swarm/tick, swarm/links, swarm/world (partition swarm/<id>) and
#              swarm/sensors (swarm/<id>/robot/*); subscribes swarm/actuation (swarm/<id>/robot/*)
#     robot-K  publishes swarm/actuation and swarm/chain in swarm/<id>/robot/K only; subscribes
#              swarm/tick (swarm/<id>), its own swarm/sensors (swarm/<id>/robot/K) and
#              swarm/chain (swarm/<id>/robot/*)
#     monitor  subscribes every topic of the run; publishes nothing (its replay is refused)
#   Every identity may publish Fast DDS's statistics topics (_fastdds_statistics_*, no partition).
# The CA's key is deleted once everything is signed: no one can issue another identity of the run.
# Exit: 0 done, 1 error (openssl's message above), 2 usage error.
set -euo pipefail

[ $# -eq 1 ] && [ "$1" != -h ] && [ "$1" != --help ] || {
    awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
    [ $# -eq 1 ] && exit 0 || exit 2
}
run=$1
[ -f "$run/config.yaml" ] && [ -f "$run/run-id" ] || {
    echo "security.sh: $run is not a run directory with a config.yaml and a run-id (swarm-keygen writes it)" >&2
    exit 2
}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
world_bin=${SWARM_BUILD_DIR:-$here/build}/run/swarm-world
[ -x "$world_bin" ] || { echo "security.sh: $world_bin is missing: build first (see README)" >&2; exit 2; }
robots=$("$world_bin" --config "$run/config.yaml" --print swarm.robots)
id=$(cat "$run/run-id")
dir=$run/security
mkdir "$dir" || { echo "security.sh: $dir exists: a run's identities are made once" >&2; exit 1; }
umask 077
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Fast DDS checks the validity of permissions against the wall clock: a day before now, for
# hosts whose clocks differ a little, to ten years on.
not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d '+10 years' +%Y-%m-%dT%H:%M:%S)
domains='<domains><id_range><min>0</min><max>232</max></id_range></domains>'

openssl req -x509 -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 3650 \
    -subj "/O=swarmswitch/OU=run $id/CN=swarm CA" -keyout "$tmp/ca.key" -out "$dir/ca.pem" 2>"$tmp/err" ||
    { cat "$tmp/err" >&2; exit 1; }

sign() { # FILE.xml OUT.p7s: an S/MIME document signed by the run's CA, as DDS Security reads it
    openssl smime -sign -text -in "$1" -out "$2" -signer "$dir/ca.pem" -inkey "$tmp/ca.key" 2>"$tmp/err" ||
        { cat "$tmp/err" >&2; exit 1; }
}

# One allow rule per (publish or subscribe, topics, partitions): Fast DDS checks an endpoint's
# partitions against the first rule that names its topic.
rule() { # publish|subscribe "TOPIC ..." "PARTITION ..." (no partition: the empty one)
    local topics= parts= t p
    for t in $2; do topics+="<topic>$t</topic>"; done
    for p in $3; do parts+="<partition>$p</partition>"; done
    echo "<allow_rule>$domains<$1><topics>$topics</topics>${parts:+<partitions>$parts</partitions>}</$1></allow_rule>"
}

identity() { # NAME RULES...: NAME's key, certificate and signed permissions
    local name=$1 subject
    shift
    openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes \
        -subj "/O=swarmswitch/OU=run $id/CN=$name" -keyout "$dir/$name.key" -out "$tmp/$name.csr" 2>"$tmp/err" &&
        openssl x509 -req -in "$tmp/$name.csr" -CA "$dir/ca.pem" -CAkey "$tmp/ca.key" -set_serial "0x$(openssl rand -hex 8)" \
            -days 3650 -out "$dir/$name.pem" 2>"$tmp/err" ||
        { cat "$tmp/err" >&2; exit 1; }
    subject=$(openssl x509 -in "$dir/$name.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
    {
        echo '<?xml version="1.0" encoding="utf-8"?>'
        echo '<dds><permissions>'
        echo "<grant name=\"$name\"><subject_name>$subject</subject_name>"
        echo "<validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
        printf '%s\n' "$@"
        rule publish '_fastdds_statistics_*' ''
        echo '<default>DENY</default></grant>'
        echo '</permissions></dds>'
    } >"$tmp/$name.permissions.xml"
    sign "$tmp/$name.permissions.xml" "$dir/$name.permissions.p7s"
}

cat >"$tmp/governance.xml" <<EOF
<?xml version="1.0" encoding="utf-8"?>
<dds><domain_access_rules><domain_rule>
  $domains
  <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
  <enable_join_access_control>true</enable_join_access_control>
  <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
  <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
  <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
  <topic_access_rules><topic_rule>
    <topic_expression>*</topic_expression>
    <enable_discovery_protection>true</enable_discovery_protection>
    <enable_liveliness_protection>true</enable_liveliness_protection>
    <enable_read_access_control>true</enable_read_access_control>
    <enable_write_access_control>true</enable_write_access_control>
    <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
    <data_protection_kind>ENCRYPT</data_protection_kind>
  </topic_rule></topic_access_rules>
</domain_rule></domain_access_rules></dds>
EOF
sign "$tmp/governance.xml" "$dir/governance.p7s"

scope=swarm/$id
identity world \
    "$(rule publish 'swarm/tick swarm/links swarm/world' "$scope")" \
    "$(rule publish swarm/sensors "$scope/robot/*")" \
    "$(rule subscribe swarm/actuation "$scope/robot/*")"
for ((k = 0; k < robots; k++)); do
    identity "robot-$k" \
        "$(rule publish 'swarm/actuation swarm/chain' "$scope/robot/$k")" \
        "$(rule subscribe swarm/tick "$scope")" \
        "$(rule subscribe swarm/sensors "$scope/robot/$k")" \
        "$(rule subscribe swarm/chain "$scope/robot/*")"
done
identity monitor \
    "$(rule subscribe 'swarm/tick swarm/links swarm/world' "$scope")" \
    "$(rule subscribe 'swarm/sensors swarm/actuation swarm/chain' "$scope/robot/*")" \
    "$(rule subscribe '_fastdds_statistics_*' '')"
chmod 644 "$dir"/*.pem "$dir"/*.p7s
chmod 755 "$dir"
echo "security.sh: a CA, $((robots + 2)) identities and their signed permissions in $dir" >&2
