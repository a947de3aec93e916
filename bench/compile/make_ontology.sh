#!/bin/sh
# A synthetic ontology of N classes (a tree WIDTH children per class, so depth grows as log N) and N/2 object
# properties, each with a domain and a range. Usage: make_ontology.sh N [WIDTH] > onto.ttl
set -eu
N=$1
W=${2:-4}
awk -v n="$N" -v w="$W" 'BEGIN {
  print "@prefix owl: <http://www.w3.org/2002/07/owl#> ."
  print "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> ."
  print "@prefix syn: <http://example.org/synthetic.owl#> ."
  print "syn:C0 a owl:Class ."
  for (i = 1; i < n; i++) printf "syn:C%d a owl:Class ; rdfs:subClassOf syn:C%d .\n", i, int((i - 1) / w)
  for (i = 0; i < n / 2; i++) printf "syn:p%d a owl:ObjectProperty ; rdfs:domain syn:C%d ; rdfs:range syn:C%d .\n", i, i % n, (i * 7) % n
}'
