# DDS Security (./tools/pecman pki, docs/RELIABILITY.md "DDS Security"):
# openssl makes the test PKI; libddsc0debian ships Cyclone's security plugins
# (libdds_security_{auth,ac,crypto}.so in /usr/lib/<triplet>/libddsc0debian/).
PECMAN_PACKAGES+=(openssl libddsc0debian)
