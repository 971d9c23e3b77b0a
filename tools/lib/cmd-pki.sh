# `pecman pki`: a test PKI for DDS Security (sourced by tools/pecman).
#
#   ./tools/pecman pki [--out DIR] [--robots robot1,robot2,...] [--domains N|MIN-MAX]
#                      [--tester NAME]... [--days N] [--force]
#
# Creates with openssl, in DIR (default build/pki):
#   ca/identity_ca.{key,cert.pem}      the identity CA (signs every participant's certificate)
#   ca/permissions_ca.{key,cert.pem}   the permissions CA (signs governance and permissions)
#   governance.xml, governance.p7s     authentication + encryption on the --domains
#   enclaves/<name>/                   one per participant, sros2 file names:
#     identity_ca.cert.pem cert.pem key.pem permissions_ca.cert.pem
#     governance.p7s permissions.xml permissions.p7s
# Participants: central, world, and one onboard per robot (enclave = the robot
# name). --tester NAME adds an identity with the rights of central + world
# (+ goal_pose) for test drivers such as pecman-onboard-probe. Point a config
# at an enclave with `dds: {security: {enclave: DIR/enclaves/<name>}}`.
# --domains: the DDS domain ids the governance and grants cover (default
# ROS_DOMAIN_ID, else 0). Keys: EC P-256; documents S/MIME-signed with -text
# (what Cyclone's plugins require). Idempotent: existing CAs, keys and
# certificates that still verify are kept, documents are re-signed only when
# their text changes; --force makes everything new. Test use only: the CA keys
# lie unencrypted next to the certificates.

pki_usage() { sed -n '3,/^$/p' "$ROOT/tools/lib/cmd-pki.sh" | sed '$d; s/^# \{0,1\}//'; }

pki_die() { echo "pecman pki: $*" >&2; exit 2; }

# pki_domains_xml SPEC: <id>N</id> or <id_range>...</id_range>.
pki_domains_xml() {
  case "$1" in
    *-*) printf '<id_range><min>%s</min><max>%s</max></id_range>' "${1%-*}" "${1#*-}" ;;
    *) printf '<id>%s</id>' "$1" ;;
  esac
}

pki_check_domains() {
  local lo hi
  case "$1" in
    *-*) lo=${1%-*}; hi=${1#*-} ;;
    *) lo=$1; hi=$1 ;;
  esac
  [[ $lo =~ ^[0-9]+$ && $hi =~ ^[0-9]+$ ]] || pki_die "--domains: expected N or MIN-MAX, got '$1'"
  [ "$lo" -le "$hi" ] && [ "$hi" -le 232 ] || pki_die "--domains: '$1' is not a range within 0..232"
}

# pki_put FILE: stdin replaces FILE only if the text differs; prints 1 if it changed.
pki_put() {
  local tmp
  tmp=$(mktemp "$1.XXXXXX")
  cat > "$tmp"
  if [ -f "$1" ] && cmp -s "$tmp" "$1"; then rm -f "$tmp"; echo 0; else chmod 644 "$tmp"; mv "$tmp" "$1"; echo 1; fi
}

# pki_ca NAME CN: ca/NAME.key + ca/NAME.cert.pem (kept if the pair matches).
pki_ca() {
  local key="$PKI_DIR/ca/$1.key" cert="$PKI_DIR/ca/$1.cert.pem"
  if [ -f "$key" ] && [ -f "$cert" ] &&
     [ "$(openssl pkey -in "$key" -pubout 2>/dev/null)" = "$(openssl x509 -in "$cert" -noout -pubkey 2>/dev/null)" ]; then
    echo "  kept    ca/$1 ($(openssl x509 -in "$cert" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'))"
    return
  fi
  (umask 077; openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$key" 2>/dev/null) ||
    pki_die "openssl genpkey failed for $key"
  openssl req -x509 -new -key "$key" -sha256 -days "$PKI_DAYS" -subj "/O=PECMAN/CN=$2" -out "$cert" 2>/dev/null ||
    pki_die "openssl req -x509 failed for $cert"
  PKI_NEW_CA=1
  echo "  created ca/$1 (CN=$2,O=PECMAN, $PKI_DAYS days)"
}

# pki_identity NAME: enclaves/NAME/{key,cert}.pem signed by the identity CA.
pki_identity() {
  local d="$PKI_DIR/enclaves/$1" subj
  mkdir -p "$d"
  if [ -f "$d/key.pem" ] && [ -f "$d/cert.pem" ] &&
     openssl verify -CAfile "$PKI_DIR/ca/identity_ca.cert.pem" "$d/cert.pem" >/dev/null 2>&1 &&
     [ "$(openssl pkey -in "$d/key.pem" -pubout 2>/dev/null)" = "$(openssl x509 -in "$d/cert.pem" -noout -pubkey)" ]; then
    subj=$(openssl x509 -in "$d/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
    if [ "$subj" = "CN=$1,O=PECMAN" ]; then echo "  kept    enclaves/$1 identity"; return; fi
  fi
  (umask 077; openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$d/key.pem" 2>/dev/null) ||
    pki_die "openssl genpkey failed for $d/key.pem"
  openssl req -new -key "$d/key.pem" -subj "/O=PECMAN/CN=$1" -out "$d/cert.csr" 2>/dev/null ||
    pki_die "openssl req failed for $1"
  openssl x509 -req -in "$d/cert.csr" -CA "$PKI_DIR/ca/identity_ca.cert.pem" -CAkey "$PKI_DIR/ca/identity_ca.key" \
    -set_serial "0x$(openssl rand -hex 8)" -days "$PKI_DAYS" -sha256 -out "$d/cert.pem" 2>/dev/null ||
    pki_die "openssl x509 -req failed for $1"
  rm -f "$d/cert.csr"
  echo "  created enclaves/$1 identity (CN=$1,O=PECMAN)"
}

# pki_sign XML P7S: S/MIME (-text) signature by the permissions CA, redone when
# the XML changed, the .p7s is missing or no longer verifies.
pki_sign() {
  local changed=$3
  if [ "$changed" = 0 ] && [ -f "$2" ] &&
     openssl smime -verify -text -in "$2" -CAfile "$PKI_DIR/ca/permissions_ca.cert.pem" -out /dev/null 2>/dev/null; then
    return 1
  fi
  openssl smime -sign -text -in "$1" -out "$2" -signer "$PKI_DIR/ca/permissions_ca.cert.pem" \
    -inkey "$PKI_DIR/ca/permissions_ca.key" || pki_die "openssl smime -sign failed for $1"
  return 0
}

pki_governance_xml() {
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- PECMAN fleet governance (generated by ./tools/pecman pki). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>$(pki_domains_xml "$PKI_DOMAINS")</domains>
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
XML
}

# pki_topics ROBOT_TOPIC_NAMES... : rt/<robot>/<name> for every robot, one per line.
pki_robot_topics() {
  local r t
  for r in "${PKI_ROBOTS[@]}"; do for t in "$@"; do echo "rt/$r/$t"; done; done
}

# pki_rules ROLE DIRECTION: the DDS topic names ROLE may publish / subscribe.
# (The topic table is docs/DDS.md "Topics and QoS"; who writes what is
# docs/RELIABILITY.md "DDS Security".)
pki_rules() {
  local role=$1 dir=$2
  echo ros_discovery_info
  case "$role:$dir" in
    central:pub)
      pki_robot_topics plan coord estop
      printf '%s\n' rt/central/heartbeat rt/fleet/markers rt/map rt/map_deltas ;;
    central:sub) pki_robot_topics map tracked_pose obstacles goal_pose heartbeat estop_state scan ;;
    world:pub) pki_robot_topics tracked_pose scan map ;;
    world:sub) pki_robot_topics cmd_vel ;;
    tester:pub) pki_rules central pub; pki_rules world pub; pki_robot_topics goal_pose ;;
    tester:sub) pki_rules central sub; pki_rules world sub ;;
    onboard:pub)
      printf 'rt/%s/%s\n' "$3" obstacles "$3" heartbeat "$3" estop_state "$3" cmd_vel \
        "$3" tracked_pose "$3" scan "$3" map ;;
    onboard:sub)
      printf 'rt/%s/%s\n' "$3" plan "$3" coord "$3" estop "$3" tracked_pose "$3" scan "$3" map
      echo rt/central/heartbeat ;;
  esac
}

pki_topics_xml() {
  local t
  sort -u | while read -r t; do printf '            <topic>%s</topic>\n' "$t"; done
}

# pki_permissions_xml NAME ROLE [ROBOT]
pki_permissions_xml() {
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- PECMAN permissions of "$1" (role $2; generated by ./tools/pecman pki). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>CN=$1,O=PECMAN</subject_name>
      <validity><not_before>$PKI_NOT_BEFORE</not_before><not_after>$PKI_NOT_AFTER</not_after></validity>
      <allow_rule>
        <domains>$(pki_domains_xml "$PKI_DOMAINS")</domains>
        <publish>
          <topics>
$(pki_rules "$2" pub "${3:-}" | pki_topics_xml)
          </topics>
        </publish>
        <subscribe>
          <topics>
$(pki_rules "$2" sub "${3:-}" | pki_topics_xml)
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
}

# pki_enclave NAME ROLE [ROBOT]: identity, CA copies, governance, permissions.
pki_enclave() {
  local d="$PKI_DIR/enclaves/$1" f changed what=""
  pki_identity "$1"
  for f in identity_ca.cert.pem permissions_ca.cert.pem; do
    cmp -s "$PKI_DIR/ca/$f" "$d/$f" 2>/dev/null || cp "$PKI_DIR/ca/$f" "$d/$f"
  done
  cmp -s "$PKI_DIR/governance.p7s" "$d/governance.p7s" 2>/dev/null || cp "$PKI_DIR/governance.p7s" "$d/governance.p7s"
  changed=$(pki_permissions_xml "$@" | pki_put "$d/permissions.xml")
  if pki_sign "$d/permissions.xml" "$d/permissions.p7s" "$changed"; then what="signed"; else what="kept"; fi
  printf '  %-7s enclaves/%s permissions (role %s)\n' "$what" "$1" "$2${3:+ of $3}"
}

# pki_date 'notBefore=...' -> YYYY-MM-DDThh:mm:ss (UTC)
pki_date() { date -u -d "${1#*=}" +%Y-%m-%dT%H:%M:%S; }

pecman_cmd() {
  local robots="robot1,robot2,robot3,robot4" force=0 t r changed
  local -a testers=()
  PKI_DIR="$ROOT/build/pki"
  PKI_DOMAINS="${ROS_DOMAIN_ID:-0}"
  PKI_DAYS=3650
  while [ $# -gt 0 ]; do
    case "$1" in
      --out) PKI_DIR=${2:?--out needs a directory}; shift 2 ;;
      --robots) robots=${2:?--robots needs robot1,robot2,...}; shift 2 ;;
      --domains) PKI_DOMAINS=${2:?--domains needs N or MIN-MAX}; shift 2 ;;
      --tester) testers+=("${2:?--tester needs a name}"); shift 2 ;;
      --days) PKI_DAYS=${2:?--days needs a number}; shift 2 ;;
      --force) force=1; shift ;;
      -h|--help) pki_usage; return 0 ;;
      *) pki_die "unknown option '$1' (see ./tools/pecman pki --help)" ;;
    esac
  done
  command -v openssl >/dev/null || pecman_setup
  command -v openssl >/dev/null || pki_die "openssl not found (apt-get install openssl)"
  pki_check_domains "$PKI_DOMAINS"
  [[ $PKI_DAYS =~ ^[1-9][0-9]*$ ]] || pki_die "--days: expected a positive integer, got '$PKI_DAYS'"
  IFS=, read -r -a PKI_ROBOTS <<< "$robots"
  [ ${#PKI_ROBOTS[@]} -gt 0 ] || pki_die "--robots: empty list"
  for r in "${PKI_ROBOTS[@]}" "${testers[@]}"; do
    [[ $r =~ ^[A-Za-z][A-Za-z0-9_]*$ ]] || pki_die "'$r' is not a ROS name token ([A-Za-z][A-Za-z0-9_]*)"
    case "$r" in central|world) pki_die "'$r' is reserved for the $r participant" ;; esac
  done
  mkdir -p "$PKI_DIR" || pki_die "cannot create $PKI_DIR"
  PKI_DIR=$(cd "$PKI_DIR" && pwd)
  if [ "$force" = 1 ]; then
    rm -rf "$PKI_DIR/ca" "$PKI_DIR/enclaves" "$PKI_DIR/governance.xml" "$PKI_DIR/governance.p7s"
  fi
  mkdir -p "$PKI_DIR/ca" "$PKI_DIR/enclaves"
  echo "pecman pki: $PKI_DIR (domains $PKI_DOMAINS; robots ${PKI_ROBOTS[*]})"
  PKI_NEW_CA=0
  pki_ca identity_ca pecman_identity_ca
  pki_ca permissions_ca pecman_permissions_ca
  PKI_NOT_BEFORE=$(pki_date "$(openssl x509 -in "$PKI_DIR/ca/permissions_ca.cert.pem" -noout -startdate)")
  PKI_NOT_AFTER=$(pki_date "$(openssl x509 -in "$PKI_DIR/ca/permissions_ca.cert.pem" -noout -enddate)")
  changed=$(pki_governance_xml | pki_put "$PKI_DIR/governance.xml")
  if pki_sign "$PKI_DIR/governance.xml" "$PKI_DIR/governance.p7s" "$changed"; then
    echo "  signed  governance (authentication + encryption, join access control)"
  else
    echo "  kept    governance"
  fi
  pki_enclave central central
  pki_enclave world world
  for r in "${PKI_ROBOTS[@]}"; do pki_enclave "$r" onboard "$r"; done
  for t in "${testers[@]}"; do pki_enclave "$t" tester; done
  echo "pecman pki: done. Use e.g.  dds: {security: {enclave: $PKI_DIR/enclaves/${PKI_ROBOTS[0]}}}"
}
