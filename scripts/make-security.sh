#!/usr/bin/env bash
# Creates the DDS-Security material of a uavsim deployment (test grade: the
# CA keys lie beside the certificates; keep them elsewhere for real use):
#
#   OUTDIR/identity_ca.pem           identity CA certificate (PKI-DH trust anchor)
#   OUTDIR/permissions_ca.pem        permissions CA certificate (signs the documents)
#   OUTDIR/governance.xml, .p7s      domain rules, S/MIME-signed by the permissions CA
#   OUTDIR/private/*.key             the two CA private keys
#   OUTDIR/<identity>/cert.pem       identity certificate, signed by the identity CA
#   OUTDIR/<identity>/key.pem        its private key
#   OUTDIR/<identity>/permissions.xml, .p7s   what it may publish and subscribe
#
# Identities: `world`, `monitor`, `agent` (one certificate any agent process
# may use; `uavsim run --secure` gives it to every agent) and, with N_AGENTS,
# `agent-0` .. `agent-<N-1>` (one key per agent process, same permissions as
# `agent`; start an agent with `--identity agent-3`).
#
# Permissions (everything else is denied):
#   world    publishes assign, tick, event, outcome; subscribes join, state
#   agent*   publishes join, state;                  subscribes assign, tick, state
#   monitor  publishes join;                         subscribes assign, tick, state, event, outcome
#
# Usage: scripts/make-security.sh OUTDIR [N_AGENTS]
# Exit codes: 0 done, 2 usage error (OUTDIR not empty, bad N_AGENTS), 1 openssl failed.
set -euo pipefail

usage() { echo "usage: $0 OUTDIR [N_AGENTS]" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
out=$1
n_agents=${2:-0}
case "$n_agents" in
  ''|*[!0-9]*) echo "$0: N_AGENTS must be a non-negative integer (got '$n_agents')" >&2; exit 2 ;;
esac
if [ "$n_agents" -gt 256 ]; then
  echo "$0: N_AGENTS must be at most 256 (got $n_agents)" >&2; exit 2
fi
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  echo "$0: $out exists and is not empty; refusing to overwrite keys" >&2; exit 2
fi
command -v openssl >/dev/null || { echo "$0: openssl not found (scripts/install-deps.sh installs it)" >&2; exit 1; }

mkdir -p "$out/private"
chmod 700 "$out/private"
days=3650
org="uavsim"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# --- the two CAs (ECDSA P-256, as PKI-DH supports ECDSA-SHA256) ----------
make_ca() {  # name common-name
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/private/$1.key" 2>/dev/null
  openssl req -new -x509 -sha256 -days "$days" -key "$out/private/$1.key" \
    -subj "/O=$org/CN=$2" -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out "$out/$1.pem"
}
make_ca identity_ca "uavsim identity CA"
make_ca permissions_ca "uavsim permissions CA"

# --- governance: every topic authenticated, access-controlled, encrypted ----
cat >"$out/governance.xml" <<'EOF'
<?xml version="1.0" encoding="utf-8"?>
<!-- uavsim domain governance: only participants with a certificate of the
     identity CA and permissions signed by the permissions CA take part;
     discovery, liveliness and every topic's metadata and data are encrypted
     (AES-GCM). Domains 0..232 (the ids uavsim accepts). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_domain_governance.xsd">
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
          <metadata_protection_kind>ENCRYPT_WITH_ORIGIN_AUTHENTICATION</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF

sign() {  # xml p7s: S/MIME (text, detached-in-multipart) signature by the permissions CA
  openssl smime -sign -text -in "$1" -out "$2" \
    -signer "$out/permissions_ca.pem" -inkey "$out/private/permissions_ca.key"
}
sign "$out/governance.xml" "$out/governance.p7s"

topics_xml() {  # topic names -> <topics> element
  printf '<topics>'
  for t in "$@"; do printf '<topic>uavsim/%s</topic>' "$t"; done
  printf '</topics>'
}

not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

# --- one identity: key, certificate, permissions --------------------------
make_identity() {  # name "pub topics" "sub topics"
  local name=$1 pub=$2 sub=$3 dir="$out/$1"
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem" 2>/dev/null
  chmod 600 "$dir/key.pem"
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/O=$org/CN=$name" -out "$tmp/$name.csr"
  printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' >"$tmp/$name.ext"
  openssl x509 -req -sha256 -days "$days" -in "$tmp/$name.csr" -CA "$out/identity_ca.pem" \
    -CAkey "$out/private/identity_ca.key" -set_serial "0x$(openssl rand -hex 8)" \
    -extfile "$tmp/$name.ext" -out "$dir/cert.pem" 2>/dev/null
  # The grant names the subject as Fast DDS prints it (RFC 2253).
  local subject
  subject=$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  cat >"$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="utf-8"?>
<!-- uavsim permissions of identity '$name' (made by scripts/make-security.sh). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>$(topics_xml $pub)</publish>
        <subscribe>$(topics_xml $sub)</subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
}

make_identity world "assign tick event outcome steps" "join state"
make_identity monitor "join" "assign tick state event outcome steps"
make_identity agent "join state" "assign tick state"
i=0
while [ "$i" -lt "$n_agents" ]; do
  make_identity "agent-$i" "join state" "assign tick state"
  i=$((i + 1))
done

# Self-check: every certificate verifies against the identity CA, every
# document against the permissions CA.
for d in "$out"/*/; do
  [ -f "$d/cert.pem" ] || continue
  openssl verify -CAfile "$out/identity_ca.pem" "$d/cert.pem" >/dev/null
  openssl smime -verify -in "$d/permissions.p7s" -CAfile "$out/permissions_ca.pem" -out /dev/null 2>/dev/null
done
openssl smime -verify -in "$out/governance.p7s" -CAfile "$out/permissions_ca.pem" -out /dev/null 2>/dev/null
echo "make-security: $out: identity and permissions CAs, governance, identities world monitor agent$(
  [ "$n_agents" -gt 0 ] && echo " agent-0..agent-$((n_agents - 1))")"
