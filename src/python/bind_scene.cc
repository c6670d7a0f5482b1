// The catalog (tasks, describe) and Scene: a seeded or loaded task instance of any domain,
// with the state text a model sees and the scene JSON (domains/task_catalog.h, the calls of
// `instructflow scene`).
#include <fmt/core.h>
#include <pybind11/stl.h>

#include <string>

#include "core/json.h"
#include "domains/task_catalog.h"
#include "llm/provider_factory.h"
#include "methods/task_file.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/json_convert.h"

namespace ifl::python {

namespace {

Json InfoJson(const domains::TaskInfo& info) {
  return {{"name", info.name},
          {"domain", info.domain},
          {"suites", info.suites},
          {"goal", info.goal},
          {"budget",
           {{"protocol_samples", info.budget.protocol_samples},
            {"paper_samples", info.budget.paper_samples},
            {"max_env_steps", info.budget.max_env_steps}}}};
}

domains::InstanceOptions Options(bool embodied, const std::string& ycb_dir) {
  return domains::InstanceOptions{.embodied = embodied, .ycb_mesh_dir = ycb_dir};
}

SceneHandle Wrap(Result<std::unique_ptr<domains::TaskInstance>> made) {
  std::unique_ptr<domains::TaskInstance> instance = Unwrap(std::move(made));
  return SceneHandle{std::shared_ptr<const domains::TaskInstance>(std::move(instance))};
}

}  // namespace

void BindScene(py::module_& m) {
  m.def(
      "tasks",
      [](const std::string& suite) {
        auto entries = Unwrap(domains::EntriesInSuite(suite));
        Json out = Json::array();
        for (const domains::CatalogEntry* e : entries) out.push_back(InfoJson(e->info));
        return ToPython(out);
      },
      py::arg("suite") = "all",
      "The catalog's tasks of `suite` as dicts (see instructflow.tasks).");
  m.def(
      "suites", [] { return domains::SuiteNames(); }, "The valid suite names.");
  m.def(
      "describe",
      [](const std::string& task) {
        const domains::CatalogEntry* entry = Unwrap(domains::LookupEntry(task));
        Json j = InfoJson(entry->info);
        j["tabletop"] = entry->tabletop != nullptr;
        return ToPython(j);
      },
      py::arg("task"), "One task's facts as a dict (see instructflow.describe).");

  py::class_<SceneHandle>(m, "Scene", R"doc(
A task's scene: one seeded (or loaded) instance of a catalog task, of any domain.

Make one with instructflow.scene(task, seed), instructflow.load_scene(task, path) or
instructflow.scene_from_json(task, data); pass it to check, solve and run_episode.
)doc")
      .def_property_readonly(
          "task", [](const SceneHandle& s) { return s.instance->info().name; }, "The task name.")
      .def_property_readonly(
          "domain", [](const SceneHandle& s) { return s.instance->info().domain; },
          "\"blocks\", \"drawing\" or \"ycb\".")
      .def_property_readonly(
          "goal", [](const SceneHandle& s) { return s.instance->info().goal; },
          "The natural-language goal given to the planner.")
      .def_property_readonly(
          "seed", [](const SceneHandle& s) { return s.instance->seed(); },
          "The seed the scene was generated for (0 for a scene loaded from JSON).")
      .def_property_readonly(
          "info", [](const SceneHandle& s) { return ToPython(InfoJson(s.instance->info())); },
          "The task's facts (name, domain, suites, goal, budget) as a dict.")
      .def(
          "state_text", [](const SceneHandle& s) { return s.instance->StateText(); },
          "The state text a model sees: RavenBelief(...) for tabletop tasks, TurtleState(...) "
          "for drawing.")
      .def(
          "to_json", [](const SceneHandle& s) { return ToPython(s.instance->SceneJson()); },
          "The scene as a JSON-compatible dict (the scene file format; scene_from_json reads "
          "it back).")
      .def(
          "to_json_text",
          [](const SceneHandle& s) { return s.instance->SceneJson().dump(1) + "\n"; },
          "The scene file text (what `instructflow scene --json` prints).")
      .def(
          "program_api",
          [](const SceneHandle& s) { return s.instance->MakeProgramApi().python_source; },
          "The Python API a plan program is written against (the text the prompts include).")
      .def(
          "initial_state",
          [](const SceneHandle& s) { return ToPython(s.instance->MakeProgramApi().initial_state); },
          "The initial state handed to gen_plan, as a dict.")
      .def("__repr__", [](const SceneHandle& s) {
        return fmt::format("<instructflow.Scene task='{}' seed={}>", s.instance->info().name,
                           s.instance->seed());
      });

  m.def(
      "make_scene",
      [](const std::string& task, std::uint64_t seed, bool embodied, const std::string& ycb_dir) {
        Result<std::unique_ptr<domains::TaskInstance>> made;
        {
          py::gil_scoped_release nogil;
          made = domains::MakeInstance(task, seed, Options(embodied, ycb_dir));
        }
        return Wrap(std::move(made));
      },
      py::arg("task"), py::arg("seed"), py::arg("embodied"), py::arg("ycb_dir"));
  m.def(
      "load_scene",
      [](const std::string& task, const std::string& path, bool embodied,
         const std::string& ycb_dir) {
        Result<std::unique_ptr<domains::TaskInstance>> made;
        {
          py::gil_scoped_release nogil;
          made = domains::LoadInstance(task, path, Options(embodied, ycb_dir));
        }
        return Wrap(std::move(made));
      },
      py::arg("task"), py::arg("path"), py::arg("embodied"), py::arg("ycb_dir"));
  m.def(
      "scene_from_json",
      [](const std::string& task, py::handle data, bool embodied, const std::string& ycb_dir) {
        const domains::CatalogEntry* entry = Unwrap(domains::LookupEntry(task));
        Json scene = Unwrap(FromPython(data, "scene"));
        Result<std::unique_ptr<domains::TaskInstance>> made;
        {
          py::gil_scoped_release nogil;
          made = entry->load(scene, "scene", Options(embodied, ycb_dir));
        }
        return Wrap(std::move(made));
      },
      py::arg("task"), py::arg("data"), py::arg("embodied"), py::arg("ycb_dir"));
  m.def(
      "task_file_scene",
      [](const std::string& path, std::uint64_t seed, bool embodied, const std::string& ycb_dir,
         const std::string& judge_spec) {
        Result<std::unique_ptr<domains::TaskInstance>> made;
        {
          py::gil_scoped_release nogil;
          made = [&]() -> Result<std::unique_ptr<domains::TaskInstance>> {
            IFL_ASSIGN_OR_RETURN(methods::TaskFile file, methods::LoadTaskFile(path));
            std::shared_ptr<llm::Provider> judge;
            if (judge_spec != "none") {
              IFL_ASSIGN_OR_RETURN(judge, llm::MakeProvider(judge_spec));
            }
            return methods::MakeTaskFileInstance(file, seed, Options(embodied, ycb_dir),
                                                 std::move(judge), judge_spec);
          }();
        }
        return Wrap(std::move(made));
      },
      py::arg("path"), py::arg("seed"), py::arg("embodied"), py::arg("ycb_dir"), py::arg("judge"));
}

}  // namespace ifl::python
