#!/usr/bin/python3
"""SkiROS2's own back end, measured: rdflib loading the SkiROS2 ontology set and answering subclass queries
(SPARQL with rdfs:subClassOf*, as SkiROS2's world model asks them), on the same queries as ezskiros'
BM_SkirosSubclassQuery (bench/launch/bench_launch.cpp): every named class against five common superclasses.

Usage: skiros2_backend.py OWL_DIR [RUNS]   (needs python3-rdflib; Debian: apt install python3-rdflib)
"""
import sys
import time

import rdflib
from rdflib.plugins.sparql import prepareQuery
from rdflib.namespace import OWL, RDF

FILES = ["skiros.owl", "skirosExtra.owl", "IEEE-1872-2015/RParts.owl", "IEEE-1872-2015/cora.owl",
         "IEEE-1872-2015/coraX.owl", "IEEE-1872-2015/sumo.owl"]
SUPERS = ["http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#Entity",
          "http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#Device",
          "http://rvmi.aau.dk/ontologies/skiros.owl#Location",
          "http://rvmi.aau.dk/ontologies/skiros.owl#Product",
          "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot"]


def load(owl_dir):
    g = rdflib.Graph()
    for f in FILES:
        g.parse(f"{owl_dir}/{f}", format="xml")
    return g


def main():
    owl_dir = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    best = None
    for _ in range(runs):
        start = time.perf_counter()
        g = load(owl_dir)
        elapsed = time.perf_counter() - start
        best = elapsed if best is None else min(best, elapsed)
    classes = sorted(str(c) for c in g.subjects(RDF.type, OWL.Class) if isinstance(c, rdflib.URIRef))
    ask = prepareQuery(
        "ASK { ?sub rdfs:subClassOf* ?super }", initNs={"rdfs": rdflib.RDFS})
    pairs = [(rdflib.URIRef(c), rdflib.URIRef(s)) for c in classes for s in SUPERS]
    best_q = None
    for _ in range(runs):
        start = time.perf_counter()
        true = sum(bool(g.query(ask, initBindings={"sub": c, "super": s}).askAnswer) for c, s in pairs)
        elapsed = time.perf_counter() - start
        best_q = elapsed if best_q is None else min(best_q, elapsed)
    print(f"rdflib {rdflib.__version__}, Python {sys.version.split()[0]}: {len(g)} triples")
    print(f"rdflib load of the six SkiROS2 files: {best * 1000:.1f} ms (best of {runs})")
    print(f"rdflib subclass queries: {len(pairs)} ({len(classes)} classes x {len(SUPERS)}), {true} true, "
          f"{best_q / len(pairs) * 1e6:.1f} us per query (best of {runs})")


if __name__ == "__main__":
    main()
