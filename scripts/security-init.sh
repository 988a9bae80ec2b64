#!/usr/bin/env bash
# DDS Security for a test bench (docs/dds.md, "Secured"): a CA, one identity per role, the signed
# governance and the signed permissions of each, with openssl from Debian.
#
#   scripts/security-init.sh DIR [NAME=ROLE]...
#
# creates (keeping a CA already in DIR/ca, so identities added later are trusted by the old ones)
#   DIR/ca/ca.key.pem, DIR/ca/ca.cert.pem   the CA (identity CA and permissions CA at once)
#   DIR/jointd, DIR/operator, DIR/observer  one directory per identity, each usable as
#                                           `jointd --security DIR/jointd`,
#                                           `jointctl ... --security DIR/operator`
# and DIR/NAME with ROLE's permissions for every NAME=ROLE given (ROLE: jointd, operator,
# observer), e.g. `scripts/security-init.sh /etc/jointd/pki alice=operator`.
# Each identity directory holds what `--security` reads:
#   identity_ca.cert.pem  permissions_ca.cert.pem  cert.pem  key.pem (0600)
#   governance.p7s  permissions.p7s  (S/MIME signed by the CA; the .xml beside them is what was signed)
# Environment: JOINTD_SECURITY_DAYS (default 3650) certificate and permissions validity.
set -euo pipefail

usage() { echo "usage: $0 DIR [NAME=ROLE]...  (ROLE: jointd, operator, observer)" >&2; exit 2; }
[ $# -ge 1 ] || usage
dir=$1
shift
days=${JOINTD_SECURITY_DAYS:-3650}
command -v openssl >/dev/null || { echo "$0: openssl not found (apt-get install openssl)" >&2; exit 2; }

identities=(jointd=jointd operator=operator observer=observer)
for a in "$@"; do
  case "$a" in
    *=jointd | *=operator | *=observer) identities+=("$a") ;;
    *) echo "$0: '$a': expected NAME=ROLE with ROLE jointd, operator or observer" >&2; exit 2 ;;
  esac
done

umask 077
mkdir -p "$dir/ca"
ca_key=$dir/ca/ca.key.pem
ca_cert=$dir/ca/ca.cert.pem
if [ ! -f "$ca_key" ] || [ ! -f "$ca_cert" ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key"
  openssl req -x509 -new -key "$ca_key" -sha256 -days "$days" -subj "/CN=jointd CA" \
    -out "$ca_cert" 2>/dev/null
fi

# Who may do what on which topic: the DDS Security 1.1 permissions of each role.
topics() { for t in "$@"; do printf '          <topic>%s</topic>\n' "$t"; done; }
# Every jointd topic is in the partition of its controller's name; rt/joint_states is in the
# default partition (ROS 2 readers), which '*' covers too.
rule() {  # publish|subscribe TOPIC...
  local kind=$1
  shift
  printf '      <%s>\n        <topics>\n%s\n        </topics>\n' "$kind" "$(topics "$@")"
  printf '        <partitions><partition>*</partition></partitions>\n      </%s>\n' "$kind"
}
grant_rules() {
  case "$1" in
    jointd)
      rule publish jointd/status jointd/events jointd/info jointd/params jointd/command_ack jointd/record \
        rt/joint_states jointd/beacon
      rule subscribe jointd/command jointd/beacon ;;
    operator)
      rule publish jointd/command
      rule subscribe jointd/status jointd/events jointd/info jointd/params jointd/command_ack jointd/record \
        rt/joint_states ;;
    observer)
      rule subscribe jointd/status jointd/events jointd/info jointd/params jointd/record rt/joint_states ;;
  esac
}

# Governance: authenticated participants only, discovery and liveliness encrypted, every jointd
# topic (and rt/joint_states) access-controlled and encrypted.
governance=$dir/ca/governance.xml
cat >"$governance" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
openssl smime -sign -text -in "$governance" -out "$dir/ca/governance.p7s" \
  -signer "$ca_cert" -inkey "$ca_key"

not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
for entry in "${identities[@]}"; do
  name=${entry%%=*}
  role=${entry#*=}
  d=$dir/$name
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
  openssl req -new -key "$d/key.pem" -subj "/CN=$name" -out "$d/cert.csr" 2>/dev/null
  openssl x509 -req -in "$d/cert.csr" -CA "$ca_cert" -CAkey "$ca_key" -CAcreateserial \
    -sha256 -days "$days" -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/cert.csr"
  cp "$ca_cert" "$d/identity_ca.cert.pem"
  cp "$ca_cert" "$d/permissions_ca.cert.pem"
  cp "$governance" "$d/governance.xml"
  cp "$dir/ca/governance.p7s" "$d/governance.p7s"
  cat >"$d/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
$(grant_rules "$role")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  openssl smime -sign -text -in "$d/permissions.xml" -out "$d/permissions.p7s" \
    -signer "$ca_cert" -inkey "$ca_key"
  chmod 600 "$d/key.pem"
  chmod 644 "$d/cert.pem" "$d/identity_ca.cert.pem" "$d/permissions_ca.cert.pem" \
    "$d"/governance.* "$d"/permissions.*
  echo "$d: CN=$name, role $role"
done
