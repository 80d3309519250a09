#include "sim/scene_composer.h"

#include <tinyxml2.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

namespace sim {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

// The composed document is compiled from memory (world.cc CompileMjcf), where a relative asset path
// would mean nothing; MuJoCo reads absolute paths from the filesystem. So every asset file is made
// absolute here, relative to the MJCF file that names it (and that file's <compiler> asset folders,
// as MuJoCo would), and checked, so that a typo names its file and element rather than failing in
// MuJoCo's compiler with the composed scene's label.
void ResolveAssetFiles(XMLElement* e, const std::string& mjcf_file, const std::filesystem::path& mesh_dir,
                       const std::filesystem::path& texture_dir) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const char* tag = c->Name();
    const bool texture = std::strcmp(tag, "texture") == 0;
    if (texture || std::strcmp(tag, "mesh") == 0 || std::strcmp(tag, "hfield") == 0 || std::strcmp(tag, "skin") == 0) {
      const std::filesystem::path& dir = texture ? texture_dir : mesh_dir;
      // A cube or skybox texture may name one file per face.
      for (const char* attr : {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"}) {
        const char* v = c->Attribute(attr);
        if (!v) continue;
        std::filesystem::path p(v);
        if (p.is_relative()) p = dir / p;
        p = p.lexically_normal();
        if (!std::filesystem::is_regular_file(p)) {
          const char* name = c->Attribute("name");
          const std::string element = std::string(tag) + (name ? " '" + std::string(name) + "'" : " (unnamed)");
          throw SceneError(mjcf_file, element, std::string(attr) + " not found: " + p.string());
        }
        c->SetAttribute(attr, p.string().c_str());
      }
    }
    ResolveAssetFiles(c, mjcf_file, mesh_dir, texture_dir);
  }
}

void LoadMjcf(const std::string& file, XMLDocument* doc) {
  if (doc->LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    throw SceneError(file, "file", std::string("cannot read as XML (") + doc->ErrorStr() + ")");
  }
  XMLElement* root = doc->FirstChildElement("mujoco");
  if (!root) throw SceneError(file, "<mujoco>", "root element missing");
  const std::filesystem::path file_dir = std::filesystem::absolute(file).parent_path();
  std::filesystem::path mesh_dir = file_dir, texture_dir = file_dir;
  // The asset folders are the file's own: once the paths are absolute they must not apply again to
  // the composed document, nor to another file's assets.
  for (XMLElement* compiler = root->FirstChildElement("compiler"); compiler;
       compiler = compiler->NextSiblingElement("compiler")) {
    if (const char* d = compiler->Attribute("assetdir")) mesh_dir = texture_dir = file_dir / d;
    if (const char* d = compiler->Attribute("meshdir")) mesh_dir = file_dir / d;
    if (const char* d = compiler->Attribute("texturedir")) texture_dir = file_dir / d;
    for (const char* attr : {"assetdir", "meshdir", "texturedir"}) compiler->DeleteAttribute(attr);
  }
  ResolveAssetFiles(root, file, mesh_dir, texture_dir);
}

// Prefixes every name inside an instance so two chairs can share one model file. Only `name`
// attributes change: references to assets (material=, mesh=, texture=) stay shared per class.
void PrefixNames(XMLElement* e, const std::string& prefix) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (const char* n = c->Attribute("name")) c->SetAttribute("name", (prefix + "/" + n).c_str());
    PrefixNames(c, prefix);
  }
}

// The model's single top-level body, cloned into `target` and renamed to the instance name.
XMLElement* CloneModelBody(const std::string& model_file, const std::string& instance, XMLDocument* target,
                           XMLElement* target_asset, std::set<std::string>* assets_done, bool joints_allowed = false,
                           XMLElement* target_actuator = nullptr) {
  XMLDocument doc;
  LoadMjcf(model_file, &doc);
  XMLElement* root = doc.FirstChildElement("mujoco");
  XMLElement* wb = root->FirstChildElement("worldbody");
  if (!wb) throw SceneError(model_file, "<worldbody>", "missing");
  XMLElement* body = wb->FirstChildElement("body");
  if (!body || body->NextSiblingElement("body")) {
    throw SceneError(model_file, "<worldbody>", "must hold exactly one top-level <body> (models/README.md)");
  }
  for (const char* forbidden : {"joint", "freejoint"}) {
    if (!joints_allowed && body->FirstChildElement(forbidden)) {
      throw SceneError(model_file, std::string("<") + forbidden + ">", "models carry no joints; the composer adds them");
    }
  }
  // Assets are shared by every instance of a model: copy them once.
  if (assets_done->insert(model_file).second) {
    if (XMLElement* asset = root->FirstChildElement("asset")) {
      for (XMLElement* a = asset->FirstChildElement(); a; a = a->NextSiblingElement()) {
        target_asset->InsertEndChild(a->DeepClone(target));
      }
    }
  }
  if (root->FirstChildElement("default")) {
    throw SceneError(model_file, "<default>", "models set attributes inline (the composer does not merge defaults)");
  }
  // An arm's actuators drive its own joints: names and joint references get the instance prefix.
  if (target_actuator) {
    if (XMLElement* act = root->FirstChildElement("actuator")) {
      for (XMLElement* a = act->FirstChildElement(); a; a = a->NextSiblingElement()) {
        auto* ac = a->DeepClone(target)->ToElement();
        for (const char* attr : {"name", "joint"}) {
          if (const char* v = ac->Attribute(attr)) ac->SetAttribute(attr, (instance + "/" + v).c_str());
        }
        target_actuator->InsertEndChild(ac);
      }
    }
  }
  auto* clone = body->DeepClone(target)->ToElement();
  PrefixNames(clone, instance);
  clone->SetAttribute("name", instance.c_str());
  clone->DeleteAttribute("pos");
  clone->DeleteAttribute("quat");
  clone->DeleteAttribute("euler");
  return clone;
}

XMLElement* Child(XMLDocument* doc, XMLElement* parent, const char* name) {
  XMLElement* e = parent->FirstChildElement(name);
  if (!e) e = parent->InsertFirstChild(doc->NewElement(name))->ToElement();
  return e;
}

}  // namespace

std::string ComposeScene(const SceneSpec& spec) {
  XMLDocument doc;
  LoadMjcf(spec.scene_file, &doc);
  XMLElement* root = doc.FirstChildElement("mujoco");
  XMLElement* wb = root->FirstChildElement("worldbody");
  if (!wb) throw SceneError(spec.scene_file, "<worldbody>", "missing");
  XMLElement* asset = Child(&doc, root, "asset");
  // Velocity actuators on the planar joints are stiff damping terms: the implicit integrator keeps
  // them stable at the 2 ms step without tuning the gains to the payload's mass.
  Child(&doc, root, "option")->SetAttribute("integrator", "implicit");
  // Until a seed places them, instances wait far outside the room, each in its own spot, so that
  // the compiled initial state has no interpenetrating furniture.
  int parked = 0;
  auto park = [&parked](XMLElement* body) {
    const double x = 100.0 + 10.0 * parked++;
    body->SetAttribute("pos", (std::to_string(x) + " 0 0").c_str());
    return x;
  };

  std::set<std::string> names, assets_done;
  auto claim = [&](const std::string& n) {
    if (n.empty() || n.find('/') != std::string::npos) {
      throw SceneError(spec.scene_file, "instance name", "'" + n + "' must be non-empty and contain no '/'");
    }
    if (!names.insert(n).second) throw SceneError(spec.scene_file, "instance name", "duplicate '" + n + "'");
  };

  for (const auto& s : spec.static_objects) {
    claim(s.name);
    XMLElement* body = CloneModelBody(s.model_file, s.name, &doc, asset, &assets_done);
    body->SetAttribute("mocap", "true");
    park(body);
    wb->InsertEndChild(body);
  }

  XMLElement* actuator = root->FirstChildElement("actuator");
  if (!actuator) actuator = root->InsertEndChild(doc.NewElement("actuator"))->ToElement();
  for (const auto& r : spec.robots) {
    claim(r.name);
    XMLElement* body = CloneModelBody(r.model_file, r.name, &doc, asset, &assets_done);
    // Planar joints first, in x, y, yaw order. With ref equal to the parked position, qpos of a robot
    // is exactly its world (x, y, yaw).
    const double parked_x = park(body);
    const char* axes[3][3] = {{"x", "slide", "1 0 0"}, {"y", "slide", "0 1 0"}, {"yaw", "hinge", "0 0 1"}};
    for (int i = 2; i >= 0; --i) {
      XMLElement* j = doc.NewElement("joint");
      j->SetAttribute("name", (r.name + "/" + axes[i][0]).c_str());
      j->SetAttribute("type", axes[i][1]);
      j->SetAttribute("axis", axes[i][2]);
      j->SetAttribute("pos", "0 0 0");
      if (i == 0) j->SetAttribute("ref", parked_x);
      body->InsertFirstChild(j);
    }
    for (int i = 0; i < 3; ++i) {
      XMLElement* a = doc.NewElement("velocity");
      a->SetAttribute("name", (r.name + "/v" + axes[i][0]).c_str());
      a->SetAttribute("joint", (r.name + "/" + axes[i][0]).c_str());
      a->SetAttribute("kv", i < 2 ? r.translational_gain : r.rotational_gain);
      actuator->InsertEndChild(a);
    }
    if (!r.carried_name.empty()) {
      claim(r.carried_name);
      body->InsertEndChild(CloneModelBody(r.carried_model_file, r.carried_name, &doc, asset, &assets_done));
    }
    wb->InsertEndChild(body);
  }
  for (const auto& a : spec.articulated) {
    claim(a.name);
    XMLElement* body = CloneModelBody(a.model_file, a.name, &doc, asset, &assets_done, true, actuator);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", a.base_position[0], a.base_position[1], a.base_position[2]);
    body->SetAttribute("pos", buf);
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g %.9g", a.base_quat[0], a.base_quat[1], a.base_quat[2], a.base_quat[3]);
    body->SetAttribute("quat", buf);
    if (!a.tool_name.empty()) {
      claim(a.tool_name);
      const std::string flange = a.name + "/tool0";
      XMLElement* mount = nullptr;
      std::vector<XMLElement*> stack = {body};
      while (!stack.empty() && !mount) {
        XMLElement* e = stack.back();
        stack.pop_back();
        for (XMLElement* ch = e->FirstChildElement("body"); ch; ch = ch->NextSiblingElement("body")) {
          if (ch->Attribute("name") && flange == ch->Attribute("name")) mount = ch;
          stack.push_back(ch);
        }
      }
      if (!mount) throw SceneError(a.model_file, "tool0", "a tool needs a flange body named \"tool0\" in the arm model");
      mount->InsertEndChild(CloneModelBody(a.tool_model_file, a.tool_name, &doc, asset, &assets_done));
    }
    wb->InsertEndChild(body);
  }
  if (!actuator->FirstChildElement()) root->DeleteChild(actuator);

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace sim
