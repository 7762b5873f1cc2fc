"""The station's OPC UA server (OPC 40100-1) with a real asyncua client over loopback, against the
real API and a worker on the session's PostgreSQL and Redis."""

from __future__ import annotations

import asyncio
import math
import threading

import httpx
import pytest
from asyncua import Client, ua
from cryptography import x509

from backend.opcua.model import CONTENT_LAYOUT, Refused, VisionState, may_call, read_result_content, result_content
from backend.opcua.plc import MethodFailed, Plc
from backend.opcua.server import OpcUaConfig, start_station, stop_station, trust_client_certificate
from bench.stack import free_port
from tests.service_support import bearer, start_worker, stop_process
from workers.vision.config import POSITIONS

ENGINEER = ("engineer-1", "engineer-password-1")
VIEWER = ("viewer-1", "viewer-password-1")


def test_state_rules_refuse_what_40100_does_not_allow():
    st = VisionState()
    with pytest.raises(Refused, match="PrepareRecipe needs"):
        st.prepare({"code": "A"})
    st.operational()
    assert st.current == "Initialized"
    st.prepare({"code": "A"})
    with pytest.raises(Refused, match="'B' is not prepared") as exc:
        st.start_job("j1", "B")
    assert exc.value.status == "BadInvalidState"
    st.start_job("j1", "A")
    with pytest.raises(Refused, match="busy: job j1"):
        st.start_job("j2", "A")
    assert not st.end_job("other") and st.end_job("j1") and st.current == "Ready"
    st.halt()
    with pytest.raises(Refused, match="already Halted"):
        st.halt()
    st.reset()
    assert st.current == "Preoperational" and not st.prepared
    assert may_call("station", "StartSingleJob") and not may_call("viewer", "StartSingleJob")
    assert may_call("mes", "GetResultListFiltered") and not may_call("engineer", "AddRecipe")


def test_result_content_layout_round_trips():
    doc = {"verdict": "NOK", "wheels": [
        {"position": "FL", "arch_height_mm": 700.5, "uncertainty_mm": 0.2, "verdict": "NOK"},
        {"position": "RR", "arch_height_mm": None, "uncertainty_mm": None, "verdict": None}]}
    content = result_content(doc)
    assert len(content) == len(CONTENT_LAYOUT) and content[0] == "NOK"
    back = read_result_content(content)
    assert back["wheels"]["FL"] == {"arch_height_mm": 700.5, "uncertainty_mm": 0.2, "verdict": "NOK"}
    assert math.isnan(back["wheels"]["RR"]["arch_height_mm"]) and back["wheels"]["RR"]["verdict"] == ""
    assert math.isnan(back["wheels"]["FR"]["uncertainty_mm"])


class StationThread:
    """The station (agent + OPC UA server) on an event loop of its own, as its process would run it."""

    def __init__(self, config: OpcUaConfig, station_key: str, read_key: str, spool):
        from backend.capture.sources import TwinSource
        from sim.camera import TwinCamera

        self.config, self.args = config, (station_key, read_key, spool)
        self.source = TwinSource(TwinCamera(), list(POSITIONS))
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, daemon=True)
        self.thread.start()
        self.server = self._run(start_station(config, self.source, *self.args, echo=lambda _: None))

    def _run(self, coro):
        return asyncio.run_coroutine_threadsafe(coro, self.loop).result(timeout=60)

    def stop(self) -> None:
        self._run(stop_station(self.server))
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)


@pytest.fixture(scope="module")
def opcua_stack(api_server, service_settings, tokens, tmp_path_factory):
    worker = start_worker(service_settings, tmp_path_factory.mktemp("opcua-worker") / "worker.log")
    folder = tmp_path_factory.mktemp("opcua")
    config = OpcUaConfig("TWIN-1", f"opc.tcp://127.0.0.1:{free_port()}", folder, api_server)
    station = StationThread(config, tokens["station"], tokens["mes"], folder / "spool")
    stack = {"station": station, "config": config, "folder": folder, "url": api_server, "tokens": tokens}
    yield stack
    stack["station"].stop()  # the restart test replaces the first one
    stop_process(worker)


def plc_run(stack, body, user=ENGINEER, mode="SignAndEncrypt"):
    """body(plc) on a connected PLC client, on a loop of this test's own."""

    async def run():
        plc = Plc(stack["config"].endpoint, stack["folder"] / "plc", *user, mode=mode)
        trust_client_certificate(stack["folder"] / "opcua", (await plc.certificate())[0])
        await plc.connect()
        try:
            while (await plc.state())[0] == "Preoperational":
                await asyncio.sleep(0.1)
            return await body(plc)
        finally:
            await plc.disconnect()

    return asyncio.run(run())


def test_state_machine_recipes_and_refusals_with_reasons(opcua_stack):
    async def body(plc: Plc):
        seen = [await plc.state(), await plc.system_state()]
        with pytest.raises(MethodFailed) as unknown:
            await plc.prepare("ZZ")
        assert unknown.value.status == "BadNotFound" and "no recipe 'ZZ'" in unknown.value.message
        assert await plc.prepare("A") == "A@v1"
        seen.append(await plc.state())
        with pytest.raises(MethodFailed) as unprepared:
            await plc.start("WTWINOPCUA0000001", "D")
        assert unprepared.value.status == "BadInvalidState" and "'D' is not prepared" in unprepared.value.message
        await plc.call(plc.state_machine, "Halt", ua.Variant(1, ua.VariantType.Int32), ua.LocalizedText("test"))
        seen += [await plc.state(), await plc.system_state()]
        with pytest.raises(MethodFailed) as halted:
            await plc.start("WTWINOPCUA0000001", "A")
        assert halted.value.status == "BadInvalidState"
        await plc.call(plc.state_machine, "Reset", ua.Variant(1, ua.VariantType.Int32), ua.LocalizedText("test"))
        while (await plc.state())[0] != "Operational":
            await asyncio.sleep(0.1)
        seen.append(await plc.state())
        with pytest.raises(MethodFailed) as continuous:
            await plc.call(plc.automatic, "StartContinuous", ua.MeasIdDataType(Id=""), ua.PartIdDataType(Id="V"),
                           ua.RecipeIdExternalDataType(Id="A"), ua.ProductIdDataType(Id="A"),
                           ua.Variant([], ua.VariantType.ExtensionObject))
        assert continuous.value.status == "BadNotSupported"
        return seen

    assert plc_run(opcua_stack, body) == [("Operational", "Initialized"), "SBY", ("Operational", "Ready"),
                                          ("Halted", ""), "SDT", ("Operational", "Initialized")]


def test_trigger_result_ready_get_result_by_id_and_acknowledge(opcua_stack):
    async def body(plc: Plc):
        await plc.prepare("A")
        job = await plc.start("WTWINOPCUA0000002", "A", meas_id="m-2")
        during = await plc.state(), await plc.system_state()
        with pytest.raises(MethodFailed) as busy:
            await plc.start("WTWINOPCUA0000003", "A")
        got = await plc.next_result(job, 60)
        handle, result = await plc.result(got.result_id)
        await plc.acknowledge(handle)
        with pytest.raises(MethodFailed) as again:
            await plc.acknowledge(handle)
        with pytest.raises(MethodFailed) as missing:
            await plc.start("WTWINOPCUA0000004", "A", twin={"index": 5})
        return job, during, busy.value, got, result, again.value, missing.value, await plc.state()

    job, during, busy, got, result, again, missing, after = plc_run(opcua_stack, body)
    assert during == (("Operational", "SingleExecution"), "PRD")
    assert busy.status == "BadInvalidState" and f"busy: job {job}" in busy.message
    assert again.status == "BadInvalidArgument" and "no result handle" in again.message
    assert missing.status == "BadNoData" and "WTWINOPCUA0000004" in missing.message
    assert after == ("Operational", "Ready")
    stored = httpx.get(f"{opcua_stack['url']}/api/v1/inspections/{got.result_id}",
                       headers=bearer(opcua_stack["tokens"]["mes"])).json()
    assert got.job_id == job == result.JobId.Id and got.part_id == "WTWINOPCUA0000002" == stored["vin"]
    assert got.content["verdict"] == stored["verdict"] and got.result_state == result.ResultState >= 1
    for wheel in stored["wheels"]:
        assert got.content["wheels"][wheel["position"]] == {
            "arch_height_mm": wheel["arch_height_mm"], "uncertainty_mm": wheel["uncertainty_mm"],
            "verdict": wheel["verdict"]}
    assert result.ResultId.Id == got.result_id and result.ExternalRecipeId.Id == "A"
    assert next(v.Value for v in result.ResultContent) == stored["verdict"]


def test_security_modes_users_and_roles(opcua_stack):
    endpoint = opcua_stack["config"].endpoint

    async def endpoints():
        return await Client(endpoint).connect_and_get_server_endpoints()

    offered = {(e.SecurityPolicyUri.rsplit("#", 1)[1], e.SecurityMode.name) for e in asyncio.run(endpoints())}
    assert offered == {("Basic256Sha256", "Sign"), ("Basic256Sha256", "SignAndEncrypt")}

    async def read_only(plc: Plc):
        results = await plc.all_results()
        with pytest.raises(MethodFailed) as denied:
            await plc.prepare("A")
        return results, denied.value

    async def read_all(plc: Plc):
        return await plc.all_results()

    # a viewer reads every result an engineer read just before (however many earlier tests left;
    # the worker may still be measuring their cars, so more may have come), and may not operate
    as_engineer = {r.ResultId.Id for r in plc_run(opcua_stack, read_all)}
    results, denied = plc_run(opcua_stack, read_only, user=VIEWER, mode="Sign")
    assert denied.status == "BadUserAccessDenied" and as_engineer <= {r.ResultId.Id for r in results}
    with pytest.raises(ua.UaStatusCodeError):
        plc_run(opcua_stack, read_only, user=("viewer-1", "wrong-password-0"))
    with pytest.raises(ua.UaStatusCodeError):
        plc_run(opcua_stack, read_only, user=(None, None))  # anonymous is off

    async def as_station(plc: Plc):  # a machine logs in with its API key
        return await plc.prepare("B")

    assert plc_run(opcua_stack, as_station, user=("key", opcua_stack["tokens"]["station"])) == "B@v1"


def test_a_client_certificate_not_on_the_trust_list_is_refused_and_kept_for_the_administrator(opcua_stack,
                                                                                                  tmp_path):
    """A new client with a valid user but an unknown certificate gets BadCertificateUntrusted; its
    certificate waits in pki/rejected/; moved into pki/trusted/, it connects."""
    pki = opcua_stack["folder"] / "opcua" / "pki"

    async def attempt() -> str:
        plc = Plc(opcua_stack["config"].endpoint, tmp_path / "new-plc", *ENGINEER)
        await plc.connect()
        try:
            return (await plc.state())[0]
        finally:
            await plc.disconnect()

    before = set(pki.joinpath("rejected").iterdir())
    with pytest.raises(ua.uaerrors.BadCertificateUntrusted):
        asyncio.run(attempt())
    (kept,) = set(pki.joinpath("rejected").iterdir()) - before
    new_cert = x509.load_der_x509_certificate((tmp_path / "new-plc" / "plc-cert.der").read_bytes())
    assert x509.load_der_x509_certificate(kept.read_bytes()) == new_cert
    kept.rename(pki / "trusted" / kept.name)  # what the administrator does, no restart
    assert asyncio.run(attempt()) in ("Operational", "Preoperational")


def test_a_server_restart_mid_line_loses_no_result(opcua_stack):
    async def cars(plc: Plc, vins):
        await plc.prepare("F")
        ids = []
        for vin in vins:
            job = await plc.start(vin, "F")
            ids.append((await plc.next_result(job, 60)).result_id)
        return ids

    cert = opcua_stack["folder"] / "opcua" / "server-cert.der"
    before = plc_run(opcua_stack, lambda plc: cars(plc, ["WTWINRESTART00001", "WTWINRESTART00002"]))
    cert_bytes = cert.read_bytes()
    station = opcua_stack["station"]
    station.stop()
    opcua_stack["station"] = StationThread(station.config, *station.args)
    after = plc_run(opcua_stack, lambda plc: cars(plc, ["WTWINRESTART00003"]))
    listed = plc_run(opcua_stack, Plc.all_results)
    assert cert.read_bytes() == cert_bytes  # generated on first start, kept after
    by_id = {r.ResultId.Id: r for r in listed}
    assert set(before + after) <= set(by_id)
    assert by_id[before[0]].PartId.Id == "WTWINRESTART00001"
    assert by_id[before[0]].JobId.Id.startswith("TWIN-1/WTWINRESTART00001/")
