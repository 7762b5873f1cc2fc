"""The station's OPC UA server (OPC 40100-1 Machine Vision) with asyncua.

The address space is the companion specification's own nodeset (Opc.Ua.MachineVision.NodeSet2.xml
beside this file, OPC Foundation, MIT licence), and one VisionSystemType instance under Objects:
VisionStateMachine (with AutomaticModeStateMachine), RecipeManagement, ResultManagement and
SystemState. The rules are backend/opcua/model.py; results are the inspection service's, read over
its REST API, and cars go in through the station's capture agent, so a restart loses nothing.
"""

from __future__ import annotations

import asyncio
import dataclasses
import logging
import socket
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import httpx
from asyncua import Node, Server, ua
from asyncua.common.instantiate_util import instantiate
from asyncua.crypto import cert_gen
from asyncua.common.utils import ServiceError
from asyncua.crypto.permission_rules import PermissionRuleset, User, UserRole
from asyncua.crypto.truststore import TrustStore
from asyncua.crypto.validator import CertificateValidator, CertificateValidatorOptions
from asyncua.server.user_managers import UserManager
from asyncua.ua.ua_binary import struct_from_binary
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.x509.oid import ExtendedKeyUsageOID

from backend.capture.agent import Agent
from backend.capture.sources import CaptureError, Trigger
from backend.opcua.model import (AUTOMATIC_STATES, E10, MV_NAMESPACE, OPERATE_METHODS, READ_METHODS, RESULT_STATES,
                                 TOP_STATES, TYPE_IDS, Refused, VisionState, captured_at_text, job_id, may_call,
                                 result_fields)
from backend.opcua.service import ServiceClient, service_role

NODESET = Path(__file__).with_name("Opc.Ua.MachineVision.NodeSet2.xml")
APP_URI = "urn:wheelarch:opcua:vision-system"
# the trust list of client certificates, and where refused ones are kept, under <data dir>/opcua
TRUSTED_DIR, REJECTED_DIR = Path("pki", "trusted"), Path("pki", "rejected")
SECURITY_POLICIES = {"Sign": ua.SecurityPolicyType.Basic256Sha256_Sign,
                     "SignAndEncrypt": ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt}
log = logging.getLogger("wheelarch.opcua")
MAX_HANDLES = 10_000


@dataclass
class OpcUaConfig:
    station: str
    endpoint: str  # opc.tcp://host:port
    data_dir: Path  # the server's certificate and key live in data_dir/opcua/
    service_url: str
    allow_anonymous: bool = False  # an anonymous session reads (viewer), it never operates
    trust_any_client: bool = False  # accept any client certificate (commissioning); else the trust list
    result_timeout_s: float = 60.0  # a car not measured by then puts the station in Error


@dataclass
class ServiceUser(User):
    service_role: str = "viewer"


class ServiceUsers(UserManager):
    """OPC UA user -> the service's role, asked of the service itself (backend/opcua/service.py).
    asyncua calls this synchronously: a login blocks the server's loop for the service's answer."""

    def __init__(self, service_url: str, allow_anonymous: bool):
        self.service_url, self.allow_anonymous = service_url, allow_anonymous

    def get_user(self, iserver, username=None, password=None, certificate=None):
        if username is None:
            return ServiceUser(role=UserRole.User, name="anonymous") if self.allow_anonymous else None
        role = service_role(self.service_url, username, password)
        if role is None:
            log.warning("opcua: login of '%s' refused by the inspection service", username)
            return None
        return ServiceUser(role=UserRole.User, name=username, service_role=role)


class MethodRoles(PermissionRuleset):
    """Every session reads and browses; method calls by the caller's service role (model.may_call);
    nobody writes or changes the address space."""

    _CALL = ua.NodeId(ua.ObjectIds.CallRequest_Encoding_DefaultBinary)
    _NEVER = frozenset(ua.NodeId(i) for i in (ua.ObjectIds.WriteRequest_Encoding_DefaultBinary,
                                               ua.ObjectIds.AddNodesRequest_Encoding_DefaultBinary,
                                               ua.ObjectIds.DeleteNodesRequest_Encoding_DefaultBinary,
                                               ua.ObjectIds.AddReferencesRequest_Encoding_DefaultBinary,
                                               ua.ObjectIds.DeleteReferencesRequest_Encoding_DefaultBinary,
                                               ua.ObjectIds.HistoryUpdateRequest_Encoding_DefaultBinary))

    def __init__(self):
        self.method_names: dict[ua.NodeId, str] = {}

    def check_validity(self, user, action_type_id, body):
        if action_type_id in self._NEVER:
            return False
        if action_type_id != self._CALL:
            return True
        params = struct_from_binary(ua.CallParameters, body.copy())  # a copy: the server decodes body after us
        role = getattr(user, "service_role", "viewer")
        return all(may_call(role, self.method_names.get(m.MethodId, "")) for m in params.MethodsToCall)


async def ensure_certificate(folder: Path, host: str) -> tuple[Path, Path]:
    """The server's certificate (DER) and key (PEM), generated on first start (valid one year)."""
    folder.mkdir(parents=True, exist_ok=True)
    cert, key = folder / "server-cert.der", folder / "server-key.pem"
    await cert_gen.setup_self_signed_certificate(key, cert, APP_URI, host,
                                                 [ExtendedKeyUsageOID.SERVER_AUTH, ExtendedKeyUsageOID.CLIENT_AUTH],
                                                 {"organizationName": "wheelarch", "commonName": "wheelarch OPC UA"})
    return cert, key


class ClientCertificates:
    """The trust list of client certificates (OPC UA Part 4 §6.1.3, the GDS folders' layout): a
    client connects only with a certificate in `<data dir>/opcua/pki/trusted/` (DER or PEM), or one
    issued by a CA there, that is in date, names the client's application URI, and may be used by a
    client. A refused one is written to `pki/rejected/` under its SHA-1 thumbprint, for an
    administrator to look at and move into trusted/; the folder is read again for each new secure
    channel, so that needs no restart. `trust_any` turns the trust list off (commissioning)."""

    def __init__(self, folder: Path, trust_any: bool = False):
        self.trusted, self.rejected, self.trust_any = folder / TRUSTED_DIR, folder / REJECTED_DIR, trust_any
        for d in (self.trusted, self.rejected):
            d.mkdir(parents=True, exist_ok=True)

    async def __call__(self, cert: x509.Certificate, app_description: ua.ApplicationDescription) -> None:
        options = CertificateValidatorOptions.EXT_VALIDATION | CertificateValidatorOptions.PEER_CLIENT
        store = None
        if not self.trust_any:
            options |= CertificateValidatorOptions.TRUSTED
            if any(self.trusted.iterdir()):
                store = TrustStore([self.trusted], [])
                await store.load()
        try:
            if not self.trust_any and store is None:
                raise ServiceError(ua.StatusCodes.BadCertificateUntrusted)
            await CertificateValidator(options, store).validate(cert, app_description)
        except ServiceError:
            name = cert.fingerprint(hashes.SHA1()).hex()  # the thumbprint, as OPC UA names certificates
            (self.rejected / f"{name}.der").write_bytes(cert.public_bytes(serialization.Encoding.DER))
            log.warning("opcua: client certificate of %s refused; kept as %s", app_description.ApplicationUri,
                        self.rejected / f"{name}.der")
            raise


def trust_client_certificate(folder: Path, certificate: Path) -> Path:
    """Put a client's certificate (DER or PEM) on the server's trust list; returns where it went."""
    trusted = folder / TRUSTED_DIR
    trusted.mkdir(parents=True, exist_ok=True)
    target = trusted / certificate.name
    target.write_bytes(certificate.read_bytes())
    return target


def _text(struct) -> str:
    """The Id of an id structure (PartIdDataType, RecipeIdExternalDataType, ...); '' when absent."""
    return "" if struct is None else (getattr(struct, "Id", None) or "").strip()


class VisionServer:
    def __init__(self, config: OpcUaConfig, agent: Agent, service: ServiceClient):
        self.config, self.agent, self.service = config, agent, service
        self.state = VisionState()
        self.server = Server(user_manager=ServiceUsers(config.service_url, config.allow_anonymous))
        self.roles = MethodRoles()
        self.loop: asyncio.AbstractEventLoop | None = None
        self.jobs: dict[str, dict] = {}  # idempotency key of the spooled car -> the job
        self.handles: dict[int, str] = {}  # result handle -> result id, until released
        self._next_handle = 1
        self._tasks: set[asyncio.Task] = set()
        self.aborted: set[str] = set()  # jobs whose ResultReady is not to be raised

    # -- building the address space ----------------------------------------------------------
    async def start(self) -> None:
        self.loop = asyncio.get_running_loop()
        s = self.server
        await s.init()
        s.set_endpoint(self.config.endpoint)
        s.set_server_name(f"wheelarch vision system {self.config.station}")
        await s.set_application_uri(APP_URI)
        host = self.config.endpoint.split("://", 1)[1].rsplit(":", 1)[0] or socket.gethostname()
        cert, key = await ensure_certificate(self.config.data_dir / "opcua", host)
        await s.load_certificate(str(cert))
        await s.load_private_key(str(key))
        s.set_security_policy(list(SECURITY_POLICIES.values()), permission_ruleset=self.roles)
        s.set_certificate_validator(ClientCertificates(self.config.data_dir / "opcua", self.config.trust_any_client))
        s.set_identity_tokens([ua.UserNameIdentityToken] + ([ua.AnonymousIdentityToken]
                                                            if self.config.allow_anonymous else []))
        await s.import_xml(str(NODESET))
        await s.load_data_type_definitions()
        self.ns = await s.get_namespace_index(MV_NAMESPACE)
        own = await s.register_namespace(f"urn:wheelarch:station:{self.config.station}")
        vision_type = s.get_node(ua.NodeId(TYPE_IDS["VisionSystemType"], self.ns))
        # the mandatory parts of the type, then the optional ones this server implements
        (vs_id,) = (await instantiate(s.nodes.objects, vision_type, bname=ua.QualifiedName(self.config.station, own),
                                      dname=ua.LocalizedText(f"VisionSystem {self.config.station}"),
                                      instantiate_optional=False))[:1]
        self.vision_system = s.get_node(vs_id)
        self.state_machine = await self._child("VisionStateMachine")
        self.automatic = await self._add_optional(self.state_machine, "AutomaticModeStateMachine",
                                                  "VisionAutomaticModeStateMachineType")
        recipes = await self._add_optional(self.vision_system, "RecipeManagement", "RecipeManagementType")
        results = await self._add_optional(self.vision_system, "ResultManagement", "ResultManagementType")
        self.system_state = await self.vision_system.add_variable(
            ua.NodeId(f"{self.config.station}.SystemState", own), ua.QualifiedName("SystemState", self.ns),
            ua.SystemStateDescriptionDataType(),
            datatype=ua.NodeId(TYPE_IDS["SystemStateDescriptionDataType"], self.ns))
        handlers = {self.state_machine: {"Halt": self.halt, "Reset": self.reset},
                    self.automatic: {"StartSingleJob": self.start_single_job, "StartContinuous": self.start_continuous,
                                     "Stop": self.stop, "Abort": self.abort},
                    recipes: {"PrepareRecipe": self.prepare_recipe, "UnprepareRecipe": self.unprepare_recipe,
                              "GetRecipeListFiltered": self.get_recipe_list},
                    results: {"GetResultById": self.get_result_by_id,
                              "GetResultComponentsById": self.get_result_components,
                              "GetResultListFiltered": self.get_result_list, "ReleaseResultHandle": self.release_handle}}
        for parent, methods in handlers.items():
            for name, handler in methods.items():
                node = await self._method(parent, name)
                self.server.link_method(node, self._answering(name, handler))
                self.roles.method_names[node.nodeid] = name
        assert set(self.roles.method_names.values()) == OPERATE_METHODS | READ_METHODS
        self.result_ready = await s.get_event_generator(ua.NodeId(TYPE_IDS["ResultReadyEventType"], self.ns),
                                                        self.vision_system)
        # asyncua types an event property whose DataType is a subtype of a built-in one (UtcTime,
        # ResultStateDataType) or BaseDataType as Null, and would send it empty: name them here
        self.result_ready.event.data_types.update(ResultState=ua.VariantType.Int32, CreationTime=ua.VariantType.DateTime,
                                                  ResultContent=ua.VariantType.Variant)
        self.error_event = await s.get_event_generator(ua.NodeId(TYPE_IDS["ErrorEventType"], self.ns),
                                                       self.vision_system)
        await self._show_state()
        await s.start()
        self._spawn(self._become_operational())

    async def _child(self, name: str, parent: Node | None = None) -> Node:
        return await (parent or self.vision_system).get_child(ua.QualifiedName(name, self.ns))

    async def _add_optional(self, parent: Node, name: str, type_name: str) -> Node:
        type_node = self.server.get_node(ua.NodeId(TYPE_IDS[type_name], self.ns))
        (node_id,) = (await instantiate(parent, type_node, bname=ua.QualifiedName(name, self.ns),
                                        dname=ua.LocalizedText(name), instantiate_optional=False))[:1]
        return self.server.get_node(node_id)

    async def _method(self, parent: Node, name: str) -> Node:
        try:
            return await self._child(name, parent)
        except ua.UaStatusCodeError:  # optional in the type: add the declaration's copy
            type_node = await parent.read_type_definition()
            declaration = await self.server.get_node(type_node).get_child(ua.QualifiedName(name, self.ns))
            (node_id,) = (await instantiate(parent, declaration, bname=ua.QualifiedName(name, self.ns)))[:1]
            return self.server.get_node(node_id)

    async def stop_server(self) -> None:
        for task in list(self._tasks):
            task.cancel()
        await self.server.stop()

    def _spawn(self, coro) -> None:
        task = asyncio.ensure_future(coro)
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    # -- state --------------------------------------------------------------------------------
    async def _show_state(self) -> None:
        st = self.state
        current = await self.state_machine.get_child("0:CurrentState")
        await current.write_value(ua.LocalizedText(st.top))
        await (await current.get_child("0:Id")).write_value(ua.NodeId(TOP_STATES[st.top], self.ns))
        auto = await self.automatic.get_child("0:CurrentState")
        await auto.write_value(ua.LocalizedText(st.automatic or ""))
        await (await auto.get_child("0:Id")).write_value(
            ua.NodeId(AUTOMATIC_STATES[st.automatic], self.ns) if st.automatic else ua.NodeId())
        code, description = E10[st.current]
        await self.system_state.write_value(ua.SystemStateDescriptionDataType(
            State=getattr(ua.SystemStateDataType, next(m.name for m in ua.SystemStateDataType
                                                       if m.name.startswith(code))),
            StateDescription=description))

    async def _become_operational(self) -> None:
        """Preoperational until the inspection service answers ready."""
        while not await self.service.ready():
            await asyncio.sleep(1.0)
        if self.state.top == "Preoperational":
            self.state.operational()
            await self._show_state()
            log.info("opcua: %s operational", self.config.station)

    def _answering(self, name: str, handler):
        """A method callback: the handler's outputs, or for Refused its status code, with the reason
        in an ErrorEventType event (a status code carries no text) and the log."""

        async def call(parent, *args):
            try:
                return await handler(*[a.Value if isinstance(a, ua.Variant) else a for a in args])
            except Refused as exc:
                log.warning("opcua: %s refused: %s (%s)", name, exc, exc.status)
                await self._report_error(f"{name}: {exc}", exc.status)
                return ua.CallMethodResult(StatusCode=ua.StatusCode(getattr(ua.StatusCodes, exc.status)))

        return call

    async def _report_error(self, message: str, status: str) -> None:
        self.error_event.event.Message = ua.LocalizedText(message)
        self.error_event.event.Severity = 500
        self.error_event.event.CausePath = status
        await self.error_event.trigger(message=message)

    # -- VisionStateMachine -------------------------------------------------------------------
    async def halt(self, cause, description):
        self.state.halt()
        await self._show_state()
        return [ua.Variant(0, ua.VariantType.Int32)]

    async def reset(self, cause, description):
        self.state.reset()
        await self._show_state()
        self._spawn(self._become_operational())
        return [ua.Variant(0, ua.VariantType.Int32)]

    async def start_single_job(self, meas_id, part_id, recipe_id, product_id, parameters):
        """One car: PartId = VIN, RecipeId = the model code (ProductId the same, when given);
        Parameters (KeyValuePair) may name the twin car: TwinIndex, DarkFrames."""
        vin, code = _text(part_id), _text(recipe_id)
        if not vin:
            raise Refused("BadInvalidArgument", "PartId (the VIN) is empty")
        if _text(product_id) and _text(product_id) != code:
            raise Refused("BadInvalidArgument", f"ProductId '{_text(product_id)}' is not RecipeId '{code}'")
        if code not in self.state.prepared and self.state.automatic in ("Initialized", "Ready"):
            await self.service.recipe(code)  # unknown -> BadNotFound with the known ones
        twin = {}
        for pair in parameters or []:
            key = pair.Key.Name if isinstance(pair.Key, ua.QualifiedName) else str(pair.Key)
            twin[{"TwinIndex": "index", "DarkFrames": "bad"}.get(key, key)] = pair.Value.Value
        pending = f"pending/{vin}"
        self.state.start_job(pending, code)  # busy, not prepared, wrong state: refused here
        await self._show_state()
        try:
            car = await asyncio.to_thread(self.agent.capture, Trigger(vin, code, twin=twin))
        except CaptureError as exc:
            self.state.end_job(pending)
            await self._show_state()
            raise Refused("BadNoData", f"car {vin}: {exc}") from None
        job = job_id(self.config.station, vin, captured_at_text(datetime.fromisoformat(car.meta["form"]["captured_at"])))
        self.state.job = job
        sent: asyncio.Future = self.loop.create_future()
        self.jobs[car.meta["idempotency_key"]] = {"job": job, "meas_id": _text(meas_id), "sent": sent}
        self._spawn(self._follow(car.meta["idempotency_key"]))
        return [ua.Variant(ua.JobIdDataType(Id=job)), ua.Variant(0, ua.VariantType.Int32)]

    def on_outcome(self, car, outcome: str, answer: dict) -> None:
        """The capture agent's sender thread: a car was stored (its inspection id) or refused."""
        job = self.jobs.get(car.meta["idempotency_key"])
        if job is not None and self.loop is not None:
            self.loop.call_soon_threadsafe(lambda: job["sent"].done() or job["sent"].set_result((outcome, answer)))

    async def _follow(self, key: str) -> None:
        """Spooled -> sent -> measured -> ResultReady, then back to Ready."""
        job = self.jobs[key]
        try:
            outcome, answer = await asyncio.wait_for(job["sent"], self.config.result_timeout_s)
            if outcome == "refused":
                raise Refused("BadInvalidArgument", f"the service refused the car ({answer.get('status')} "
                                                    f"{answer.get('code')}: {answer.get('message')})")
            inspection = await self.service.stored(answer["id"], self.config.result_timeout_s)
            if job["job"] not in self.aborted:
                await self._raise_result_ready(inspection, job["meas_id"])
            if self.state.end_job(job["job"]):
                await self._show_state()
        except (Refused, TimeoutError, httpx.HTTPError) as exc:
            message = str(exc) or f"no answer from the inspection service within {self.config.result_timeout_s:g} s"
            if self.state.job == job["job"]:
                self.state.error()
                await self._show_state()
            await self._report_error(f"job {job['job']}: {message}", getattr(exc, "status", "BadTimeout"))
        finally:
            self.jobs.pop(key, None)
            self.aborted.discard(job["job"])

    async def _raise_result_ready(self, inspection: dict, meas_id: str) -> None:
        ev = self.result_ready.event
        result = self._result_struct(inspection)
        for f in dataclasses.fields(result):
            value = getattr(result, f.name)
            if f.name != "Encoding" and value is not None:
                setattr(ev, f.name, value)
        ev.MeasId = ua.MeasIdDataType(Id=meas_id) if meas_id else None
        ev.Severity = 100
        await self.result_ready.trigger(message=f"result {inspection['id']} of {inspection['vin']}: "
                                                f"{inspection['verdict'] or inspection['status']}")

    async def start_continuous(self, meas_id, part_id, recipe_id, product_id, parameters):
        raise Refused("BadNotSupported", "ContinuousExecution is not offered: every car needs its VIN, so the line "
                                         "starts one single job per car")

    async def stop(self, cause, description):
        self.state.stop()  # the car's result is still stored and announced
        await self._show_state()
        return [ua.Variant(0, ua.VariantType.Int32)]

    async def abort(self, cause, description):
        self.aborted.add(self.state.stop())  # its result is stored (GetResultListFiltered) but not announced
        await self._show_state()
        return [ua.Variant(0, ua.VariantType.Int32)]

    # -- RecipeManagement ---------------------------------------------------------------------
    @staticmethod
    def _internal_id(recipe: dict):
        return ua.RecipeIdInternalDataType(Id=f"{recipe['code']}@v{recipe['version']}")

    async def prepare_recipe(self, external_id, internal_id):
        code = _text(external_id)
        if not code:
            raise Refused("BadInvalidArgument", "ExternalId (the vehicle-model code) is empty")
        recipe = await self.service.recipe(code)
        self.state.prepare(recipe)
        await self._show_state()
        return [ua.Variant(self._internal_id(recipe)), ua.Variant(True), ua.Variant(0, ua.VariantType.Int32)]

    async def unprepare_recipe(self, external_id, internal_id):
        recipe = self.state.prepared.get(_text(external_id))
        self.state.unprepare(_text(external_id))
        await self._show_state()
        return [ua.Variant(self._internal_id(recipe)), ua.Variant(0, ua.VariantType.Int32)]

    async def get_recipe_list(self, external_id, product_id, is_prepared, max_results, start_index, timeout):
        wanted = {_text(external_id), _text(product_id)} - {""}
        rows = [r for r in await self.service.recipes() if not wanted or r["code"] in wanted]
        if is_prepared in (ua.TriStateBooleanDataType.TRUE_1, ua.TriStateBooleanDataType.FALSE_0):
            want = is_prepared == ua.TriStateBooleanDataType.TRUE_1
            rows = [r for r in rows if (r["code"] in self.state.prepared) == want]
        page = rows[start_index:start_index + max_results] if max_results else rows[start_index:]
        complete = start_index + len(page) >= len(rows)
        return [ua.Variant(complete), ua.Variant(len(page), ua.VariantType.UInt32),
                ua.Variant(self._new_handle(""), ua.VariantType.UInt32),
                ua.Variant([self._internal_id(r) for r in page], ua.VariantType.ExtensionObject),
                ua.Variant(0, ua.VariantType.Int32)]

    # -- ResultManagement ---------------------------------------------------------------------
    def _new_handle(self, result_id: str) -> int:
        handle, self._next_handle = self._next_handle, self._next_handle + 1
        self.handles[handle] = result_id
        if len(self.handles) > MAX_HANDLES:  # a client that never releases does not grow the server
            del self.handles[next(iter(self.handles))]
        return handle

    def _result_struct(self, inspection: dict):
        f = result_fields(inspection)
        return ua.ResultDataType(
            ResultId=ua.ResultIdDataType(Id=f["ResultId"]), IsPartial=f["IsPartial"], IsSimulated=f["IsSimulated"],
            ResultState=f["ResultState"], PartId=ua.PartIdDataType(Id=f["PartId"]),
            ExternalRecipeId=ua.RecipeIdExternalDataType(Id=f["ExternalRecipeId"]),
            InternalRecipeId=ua.RecipeIdInternalDataType(Id=f["InternalRecipeId"]),
            ProductId=ua.ProductIdDataType(Id=f["ProductId"]),
            InternalConfigurationId=ua.ConfigurationIdDataType(Id=f["InternalConfigurationId"]),
            JobId=ua.JobIdDataType(Id=f["JobId"]), CreationTime=_time(f["CreationTime"]),
            # optional: left out for an inspection the service never completed (no end time)
            ProcessingTimes=None if f["EndTime"] is None else ua.ProcessingTimesDataType(
                StartTime=_time(f["StartTime"]), EndTime=_time(f["EndTime"]),
                ProcessingDuration=f["ProcessingDuration_ms"]),
            ResultContent=[ua.Variant(v) for v in f["ResultContent"]])

    async def _own_result(self, result_id) -> dict:
        inspection = await self.service.inspection(_text(result_id))
        if inspection["station"] != self.config.station:
            raise Refused("BadNotFound", f"result '{_text(result_id)}' is not of station {self.config.station}")
        return inspection

    async def get_result_by_id(self, result_id, timeout):
        inspection = await self._own_result(result_id)
        return [ua.Variant(self._new_handle(inspection["id"]), ua.VariantType.UInt32),
                ua.Variant(self._result_struct(inspection)), ua.Variant(0, ua.VariantType.Int32)]

    async def get_result_components(self, result_id, timeout):
        r = self._result_struct(await self._own_result(result_id))
        handle = self._new_handle(r.ResultId.Id)
        return [ua.Variant(False), ua.Variant(handle, ua.VariantType.UInt32), ua.Variant(r.IsPartial),
                ua.Variant(r.IsSimulated), ua.Variant(r.ResultState, ua.VariantType.Int32),
                ua.Variant(ua.MeasIdDataType(Id="")), ua.Variant(r.PartId), ua.Variant(r.ExternalRecipeId),
                ua.Variant(r.InternalRecipeId), ua.Variant(r.ProductId), ua.Variant(ua.ConfigurationIdDataType(Id="")),
                ua.Variant(r.InternalConfigurationId), ua.Variant(r.JobId),
                ua.Variant(r.CreationTime, ua.VariantType.DateTime), ua.Variant(r.ProcessingTimes),
                ua.Variant(r.ResultContent, ua.VariantType.Variant), ua.Variant(0, ua.VariantType.Int32)]

    async def get_result_list(self, result_state, meas_id, part_id, external_recipe_id, internal_recipe_id,
                              external_configuration_id, internal_configuration_id, product_id, job_id_filter,
                              max_results, start_index, timeout):
        """The station's stored results, newest first: PartId (VIN), recipe/product (model), ResultState
        and JobId filter; MeasId and configuration ids are not stored, so filtering by them is refused."""
        if _text(meas_id) or _text(external_configuration_id):
            raise Refused("BadNotSupported", "results cannot be filtered by MeasId or ExternalConfigurationId: "
                                             "the inspection service does not store them")
        models = {_text(external_recipe_id), _text(product_id), _text(internal_recipe_id).split("@")[0]} - {""}
        if len(models) > 1:
            return self._result_list([], True)
        verdict = next((v for v, n in RESULT_STATES.items() if n == result_state), None) if result_state else None
        if result_state and verdict is None and result_state != -1:
            return self._result_list([], True)
        limit = max_results or 500
        rows, complete = await self.service.inspections(self.config.station, _text(part_id) or None,
                                                        next(iter(models), None), verdict, start_index + limit)
        structs = [self._result_struct(r) for r in rows]
        if result_state == -1:
            structs = [s for s in structs if s.ResultState == -1]
        if _text(job_id_filter):
            structs = [s for s in structs if s.JobId.Id == _text(job_id_filter)]
        return self._result_list(structs[start_index:], complete)

    def _result_list(self, structs: list, complete: bool) -> list:
        return [ua.Variant(complete), ua.Variant(len(structs), ua.VariantType.UInt32),
                ua.Variant(self._new_handle(""), ua.VariantType.UInt32),
                ua.Variant(structs, ua.VariantType.ExtensionObject), ua.Variant(0, ua.VariantType.Int32)]

    async def release_handle(self, handle):
        """The client acknowledges a result it has read (the handle GetResultById gave it)."""
        if self.handles.pop(handle, None) is None:
            raise Refused("BadInvalidArgument", f"no result handle {handle} (released already, or never given)")
        return [ua.Variant(0, ua.VariantType.Int32)]


def _time(text: str | None) -> datetime | None:
    return None if text is None else datetime.fromisoformat(text)


async def start_station(config: OpcUaConfig, source, station_key: str, read_key: str, spool_dir: Path,
                        echo=print) -> VisionServer:
    """The station as one process: its capture agent (this source, a spool, the station key) and the
    OPC UA server in front of it. stop_station() ends both."""
    from backend.capture.spool import Spool

    agent = Agent(config.station, source, Spool(spool_dir), config.service_url, station_key, echo=echo)
    server = VisionServer(config, agent, ServiceClient(config.service_url, read_key))
    agent.on_outcome = server.on_outcome
    agent.start()
    try:
        await server.start()
    except BaseException:
        await asyncio.to_thread(agent.stop)
        raise
    return server


async def stop_station(server: VisionServer) -> None:
    await server.stop_server()
    await server.service.close()
    await asyncio.to_thread(server.agent.stop)
