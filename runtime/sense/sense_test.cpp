#include "runtime/sense/sense.h"

#include <doctest/doctest.h>

#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

TEST_CASE("the standard registry implements every sense std/manipulation.btg declares") {
  Example blocks("blocks.btg");
  for (const model::Sense& sense : blocks.domain->senses) {
    const SenseDefinition* found = standardSenses().find(blocks.domain->nameOf(sense.name));
    REQUIRE_MESSAGE(found, blocks.domain->nameOf(sense.name));
    CHECK(found->params.size() == sense.params.size());
    CHECK(found->realize);
  }
  CHECK(standardSenses().find("near"));
  CHECK_FALSE(standardSenses().find("levitating"));
}

TEST_CASE("a predicate sensor maps predicate arguments onto scene bodies") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  const model::GroundLiteral on = blocks.literal("On(a, table)");
  std::optional<SenseCall> call = sensor.call(on.predicate, on.args);
  REQUIRE(call);
  CHECK(call->sense->name == "resting_on");
  CHECK(call->bodies == SenseArgs{blocks.body("a"), blocks.body("table")});
  // Wrong arity or unknown objects cannot be sensed, and nothing crashes.
  CHECK_FALSE(sensor.call(on.predicate, {on.args[0]}));
  CHECK_FALSE(sensor.call(on.predicate, {on.args[0], 999}));
  CHECK_FALSE(sensor.call(12345, on.args));
}

TEST_CASE("a sensor says why a predicate cannot be sensed") {
  Example blocks("blocks.btg");
  model::Domain domain = *blocks.domain;
  model::TaskSet set = *blocks.set;
  // A predicate without a sense, one bound to a sense the runtime lacks, and a symbolic object.
  model::Predicate plain;
  plain.name = domain.symbols.intern("Tidy");
  domain.predicates.push_back(plain);
  model::Sense levitating;
  levitating.name = domain.symbols.intern("levitating");
  domain.senses.push_back(levitating);
  model::Predicate floating = plain;
  floating.name = domain.symbols.intern("Floating");
  floating.params.resize(1);
  floating.sense = model::SenseBinding{static_cast<model::SenseId>(domain.senses.size() - 1), {0}};
  domain.predicates.push_back(floating);
  model::Object ghost;
  ghost.name = domain.symbols.intern("ghost");
  set.objects.push_back(ghost);

  PredicateSensor sensor(domain, set);
  DiagnosticSink diags;
  const auto tidy = static_cast<model::PredicateId>(domain.predicates.size() - 2);
  const auto floats = static_cast<model::PredicateId>(domain.predicates.size() - 1);
  const model::GroundLiteral on = blocks.literal("On(a, table)");
  CHECK(sensor.diagnose(tidy, {}, {}, diags));
  CHECK(sensor.diagnose(floats, {0}, {}, diags));
  CHECK(sensor.diagnose(on.predicate, {on.args[0], model::ObjectIndex(set.objects.size() - 1)}, {},
                        diags));
  CHECK_FALSE(sensor.diagnose(on.predicate, on.args, {}, diags));
  REQUIRE(diags.diagnostics().size() == 3);
  CHECK(diags.diagnostics()[0].kind == DiagnosticKind::PredicateNotSensed);
  CHECK(diags.diagnostics()[1].kind == DiagnosticKind::SenseNotImplemented);
  CHECK(diags.diagnostics()[1].message.find("resting_on") != std::string::npos);
  CHECK(diags.diagnostics()[2].kind == DiagnosticKind::ObjectNotInScene);
  CHECK(diags.diagnostics()[2].message.find("'ghost'") != std::string::npos);
}

}  // namespace
}  // namespace btgc::sense
