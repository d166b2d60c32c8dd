#!/usr/bin/python3
"""Issue 33, N9: the citation metadata read by real readers.

citation_test.py REPO: CITATION.cff read by a YAML 1.1 reader (PyYAML) and a
YAML 1.2 reader (ruamel.yaml) gives one document, every identifier-like value
in it is text, and the study's reference (volume 74, article 061302, its DOI)
is the same there, in data/archive/datacite.json (DataCite 4.4 relatedItems)
and in data/archive/ro-crate-metadata.json (the RO-Crate 1.1 root entity, as a
JSON-LD reader finds it: from the metadata descriptor, by @id). Debian's
python3-yaml and python3-ruamel.yaml (the Makefile's package list).
"""
import json
import os
import sys

import yaml  # YAML 1.1
from ruamel.yaml import YAML  # YAML 1.2

STUDY = {"volume": "74", "article": "061302", "doi": "10.1103/PhysRevE.74.061302"}
# Keys of CFF 1.2.0 whose values identify (versions, dates, DOIs, numbers of
# volumes, issues and pages): text, never a number or a date a reader converts.
IDENTIFIER_KEYS = {"cff-version", "version", "date-released", "date-published", "doi", "volume", "issue", "start",
                   "end", "number", "issn", "isbn", "pages", "year-original", "value"}

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)


def walk(node, path=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from walk(v, f"{path}.{k}" if path else k)
            if k in IDENTIFIER_KEYS:
                yield f"{path}.{k}" if path else k, v
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from walk(v, f"{path}[{i}]")


def cff_reference(doc, reader):
    articles = [r for r in doc.get("references", []) if r.get("type") == "article"]
    check(len(articles) == 1, f"CITATION.cff ({reader}): expected one article reference, got {len(articles)}")
    a = articles[0] if articles else {}
    return {"volume": a.get("volume"), "article": a.get("start"), "doi": a.get("doi")}


def main(repo):
    cff_path = os.path.join(repo, "CITATION.cff")
    with open(cff_path, encoding="utf-8") as f:
        text = f.read()
    y11 = yaml.safe_load(text)
    y12 = YAML(typ="safe", pure=True).load(text)
    check(y11 == y12, "CITATION.cff: the YAML 1.1 and YAML 1.2 readers read different documents: "
          + ", ".join(f"{p}: {a!r} / {b!r}" for (p, a), (_, b) in zip(walk(y11), walk(y12)) if a != b))
    for reader, doc in (("YAML 1.1", y11), ("YAML 1.2", y12)):
        for p, v in walk(doc):
            check(isinstance(v, str), f"CITATION.cff ({reader}): {p} is {v!r}, a {type(v).__name__}, not text")
    refs = {"CITATION.cff (YAML 1.1)": cff_reference(y11, "YAML 1.1"),
            "CITATION.cff (YAML 1.2)": cff_reference(y12, "YAML 1.2")}

    with open(os.path.join(repo, "data/archive/datacite.json"), encoding="utf-8") as f:
        dc = json.load(f)
    related = [r for r in dc.get("relatedIdentifiers", []) if r.get("relatedIdentifierType") == "DOI"]
    check([r.get("relatedIdentifier") for r in related] == [STUDY["doi"]],
          f"datacite.json: relatedIdentifiers: expected the study's DOI, got {related}")
    items = [i for i in dc.get("relatedItems", []) if i.get("relatedItemType") == "JournalArticle"]
    check(len(items) == 1, f"datacite.json: expected one JournalArticle in relatedItems, got {len(items)}")
    item = items[0] if items else {}
    ident = item.get("relatedItemIdentifier", {})
    check(ident.get("relatedItemIdentifierType") == "DOI", f"datacite.json: the related item's identifier {ident}")
    check(item.get("numberType") == "Article", f"datacite.json: numberType {item.get('numberType')!r}")
    refs["datacite.json"] = {"volume": item.get("volume"), "article": item.get("number"),
                             "doi": ident.get("relatedItemIdentifier")}

    with open(os.path.join(repo, "data/archive/ro-crate-metadata.json"), encoding="utf-8") as f:
        crate = json.load(f)
    check(crate.get("@context") == "https://w3id.org/ro/crate/1.1/context",
          f"ro-crate-metadata.json: @context {crate.get('@context')!r}")
    graph = crate.get("@graph", [])
    ids = [e.get("@id") for e in graph]
    check(len(ids) == len(set(ids)) and None not in ids, "ro-crate-metadata.json: @id missing or given twice")
    by_id = {e.get("@id"): e for e in graph}

    def types(e):
        t = e.get("@type", [])
        return t if isinstance(t, list) else [t]

    def ref(e, key):  # the entity a property points to by @id (JSON-LD: a node reference)
        v = e.get(key)
        target = by_id.get(v.get("@id")) if isinstance(v, dict) else None
        check(target is not None, f"ro-crate-metadata.json: {e.get('@id')}: {key} {v!r} names no entity of the graph")
        return target or {}

    descriptor = by_id.get("ro-crate-metadata.json", {})
    check(str(descriptor.get("conformsTo", {}).get("@id", "")).startswith("https://w3id.org/ro/crate/1.1"),
          "ro-crate-metadata.json: the metadata descriptor does not conform to RO-Crate 1.1")
    root = ref(descriptor, "about")
    check("Dataset" in types(root), f"ro-crate-metadata.json: the root entity's @type {root.get('@type')!r}")
    for key in ("name", "description", "datePublished", "license"):  # RO-Crate 1.1: the root's required properties
        check(bool(root.get(key)), f"ro-crate-metadata.json: the root entity has no {key}")
    ref(root, "license")
    article = ref(root, "citation")
    check("ScholarlyArticle" in types(article), f"ro-crate-metadata.json: the citation's @type {article.get('@type')!r}")
    volume = ref(article, "isPartOf")
    check("PublicationVolume" in types(volume), f"ro-crate-metadata.json: the article's volume {volume}")
    identifier = article.get("identifier", "")
    check(article.get("@id") == identifier, "ro-crate-metadata.json: the article's @id is not its identifier")
    refs["ro-crate-metadata.json"] = {"volume": volume.get("volumeNumber"), "article": article.get("pagination"),
                                      "doi": identifier[len("https://doi.org/"):]
                                      if identifier.startswith("https://doi.org/") else identifier}

    for where, r in refs.items():
        check(r == STUDY, f"{where}: the study's reference is {r}, expected {STUDY}")
    for message in failures:
        print("FAIL:", message)
    if failures:
        return 1
    print(f"the study's reference, volume {STUDY['volume']}, article {STUDY['article']}, DOI {STUDY['doi']}, "
          f"is the same in {', '.join(refs)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
