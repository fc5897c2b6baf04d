"""An SROS2 keystore made with the ``openssl`` command, for a machine without ``sros2`` (it is not on PyPI).

The layout and the files are those of ``ros2 security create_keystore`` / ``create_enclave`` /
``create_permission`` (sros2 0.13, ROS 2 Jazzy)::

    keystore/
      public/ca.cert.pem, identity_ca.cert.pem, permissions_ca.cert.pem   (one self-signed CA)
      private/ca.key.pem, identity_ca.key.pem, permissions_ca.key.pem
      enclaves/governance.xml, governance.p7s
      enclaves/<enclave>/cert.pem, key.pem, identity_ca.cert.pem, permissions_ca.cert.pem,
                         governance.p7s, permissions.xml, permissions.p7s

Keys are prime256v1 (DDS Security 9.3.1), certificates SHA-256 for ten years, the XML
documents S/MIME-signed by the permissions CA in clear text, as sros2 signs them. On a ROS
machine use sros2 itself (``docs/ros.md``, secure mode); this module lets the graph's policy be
turned into a keystore where only the PyPI wheels are, to try a participant in Enforce mode.
"""

from __future__ import annotations

import os
import secrets
import shutil
import subprocess
import tempfile
from pathlib import Path

from hexrotor_control.tools.bringup.security_policy import governance_xml, permissions_xml, read_policy

CA_NAME = "sros2CA"  # sros2's common name for the keystore's CA
DAYS = 3650


class KeystoreError(RuntimeError):
    """The ``openssl`` command is missing or failed."""


def _openssl(*args: str, stdin: bytes | None = None) -> bytes:
    exe = shutil.which("openssl")
    if exe is None:
        raise KeystoreError("the openssl command is not installed (apt-get install openssl)")
    done = subprocess.run([exe, *args], input=stdin, capture_output=True, check=False)
    if done.returncode != 0:
        raise KeystoreError(f"openssl {args[0]}: {done.stderr.decode(errors='replace').strip()}")
    return done.stdout


def _key(path: Path) -> None:
    _openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", str(path))
    path.chmod(0o600)


def _subject(common_name: str) -> str:
    return "/CN=" + common_name.replace("/", r"\/")  # an enclave name is a path: its slashes are not field separators


def _link(target: Path, link: Path) -> None:
    if link.is_symlink() or link.exists():
        link.unlink()
    link.symlink_to(os.path.relpath(target, link.parent))


def _sign(document: Path, signed: Path, keystore: Path) -> None:
    ca_cert, ca_key = keystore / "public" / "permissions_ca.cert.pem", keystore / "private" / "permissions_ca.key.pem"
    _openssl("smime", "-sign", "-text", "-md", "sha256", "-in", str(document), "-out", str(signed), "-signer", str(ca_cert), "-inkey", str(ca_key))


def create_keystore(keystore: Path, domain_id: int = 0) -> Path:
    """A keystore at ``keystore``: one CA as identity and permissions CA, the governance for ``domain_id`` signed (as ``ros2 security create_keystore``)."""
    pub, priv, enc = keystore / "public", keystore / "private", keystore / "enclaves"
    for d in (pub, priv, enc):
        d.mkdir(parents=True, exist_ok=True)
    ca_key, ca_cert = priv / "ca.key.pem", pub / "ca.cert.pem"
    if not ca_cert.is_file():
        _key(ca_key)
        ext = ("-addext", "basicConstraints=critical,CA:TRUE,pathlen:1")
        _openssl("req", "-x509", "-new", "-key", str(ca_key), "-subj", _subject(CA_NAME), "-days", str(DAYS), "-sha256", *ext, "-out", str(ca_cert))
    for role in ("identity_ca", "permissions_ca"):
        _link(ca_cert, pub / f"{role}.cert.pem")
        _link(ca_key, priv / f"{role}.key.pem")
    governance = enc / "governance.xml"
    governance.write_text(governance_xml(domain_id), encoding="utf-8")
    _sign(governance, enc / "governance.p7s", keystore)
    return keystore


def create_enclave(keystore: Path, enclave: str) -> Path:
    """An enclave's key and certificate (``CN=<enclave>``, by the identity CA), links to the CAs and governance (``ros2 security create_enclave``)."""
    folder = keystore / "enclaves" / enclave.strip("/")
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("identity_ca.cert.pem", "permissions_ca.cert.pem"):
        _link(keystore / "public" / name, folder / name)
    _link(keystore / "enclaves" / "governance.p7s", folder / "governance.p7s")
    key, cert = folder / "key.pem", folder / "cert.pem"
    if not (key.is_file() and cert.is_file()):
        _key(key)
        with tempfile.TemporaryDirectory() as tmp:
            csr, ext = Path(tmp) / "id.csr", Path(tmp) / "ext.cnf"
            ext.write_text("basicConstraints=CA:FALSE\n", encoding="utf-8")
            _openssl("req", "-new", "-key", str(key), "-subj", _subject(enclave), "-out", str(csr))
            ca = ("-CA", str(keystore / "public" / "identity_ca.cert.pem"), "-CAkey", str(keystore / "private" / "identity_ca.key.pem"))
            serial = ("-set_serial", str(secrets.randbits(63)))
            _openssl("x509", "-req", "-in", str(csr), *ca, *serial, "-days", str(DAYS), "-sha256", "-extfile", str(ext), "-out", str(cert))
    return folder


def create_permission(keystore: Path, enclave: str, policy: Path, domain_id: int = 0) -> Path:
    """The enclave's permissions from ``policy`` (sros2's policy format), signed by the permissions CA (as ``ros2 security create_permission``)."""
    folder = keystore / "enclaves" / enclave.strip("/")
    cert = folder / "cert.pem"
    dates = _openssl("x509", "-in", str(cert), "-noout", "-startdate", "-enddate").decode().splitlines()
    validity = tuple(_iso(line.split("=", 1)[1]) for line in dates)
    doc = folder / "permissions.xml"
    doc.write_text(permissions_xml(read_policy(policy), enclave, domain_id, validity), encoding="utf-8")
    _sign(doc, folder / "permissions.p7s", keystore)
    return doc


def generate_artifacts(keystore: Path, policy: Path, domain_id: int = 0) -> list[str]:
    """Keystore, every enclave of ``policy`` and its permissions (``ros2 security generate_artifacts -k KEYSTORE -p POLICY``); the enclaves' names."""
    create_keystore(keystore, domain_id)
    names = list(read_policy(policy))
    for name in names:
        create_enclave(keystore, name)
        create_permission(keystore, name, policy, domain_id)
    return names


def verify(keystore: Path, enclave: str) -> list[str]:
    """What ``openssl`` says of an enclave's files: its certificate against the identity CA, the signed documents against the permissions CA."""
    folder = keystore / "enclaves" / enclave.strip("/")
    said = [_openssl("verify", "-CAfile", str(folder / "identity_ca.cert.pem"), str(folder / "cert.pem")).decode().strip()]
    for name in ("governance.p7s", "permissions.p7s"):
        _openssl("smime", "-verify", "-in", str(folder / name), "-CAfile", str(folder / "permissions_ca.cert.pem"), "-out", os.devnull)
        said.append(f"{name}: signature verified")
    return said


def _iso(openssl_date: str) -> str:
    """``Dec 24 20:00:00 2026 GMT`` as ``2026-12-24T20:00:00`` (the permissions' validity)."""
    from datetime import datetime

    return datetime.strptime(openssl_date.strip().removesuffix(" GMT"), "%b %d %H:%M:%S %Y").strftime("%Y-%m-%dT%H:%M:%S")
