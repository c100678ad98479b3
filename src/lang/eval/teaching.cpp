// The teaching library: steps(expr) and cost(expr), special forms the evaluator runs itself (it
// records the argument's steps, or counts its operations in a scope of its own), and compare(task),
// the lecture's advantages slide as counts that quatcalc measures at run time by running the
// algebra's own formulas — quaternion against matrix — each in a count scope of its own.
#include <array>

#include "algebra/op_counts.hpp"
#include "algebra/rotation.hpp"
#include "lang/eval/builtins.hpp"
#include "lang/eval/session.hpp"
#include "lang/eval/teaching.hpp"

namespace qc::lang {

namespace {

using algebra::CountScope;
using algebra::Matrix3;
using algebra::Matrix4;
using algebra::OpCounts;
using number::Context;

// The nonzero counts as a record (mul: 16, add: 12), or the number 0 when nothing was used.
Value brief_counts(const OpCounts& c, Context& ctx) {
  Record r;
  auto field = [&](const char* name, long n) {
    if (n != 0) r.fields.push_back(Field{name, Number::integer(ctx, n)});
  };
  field("mul", c.mul);
  field("add", c.add);
  field("div", c.div);
  field("sqrt", c.sqrt);
  field("trig", c.trig);
  if (r.fields.empty()) return Number::integer(ctx, 0);
  return r;
}

// What `work` costs, counted apart from everything around it.
template <typename F>
OpCounts measure(F&& work) {
  CountScope scope(true);
  work();
  return scope.counts();
}

Value steps_fn(std::span<const Value> args, Session&) { return args[0]; }

// The evaluator runs cost(expr) itself (SpecialForm::cost); a call with the value already
// evaluated has nothing left to count.
Value cost_fn(std::span<const Value>, Session& s) { return counts_record(OpCounts{}, s.context); }

Value compare_fn(std::span<const Value> args, Session& s) {
  const std::string& task = std::get<Text>(args[0]).text;
  Context& ctx = s.context;
  CountScope setup(true);  // building the samples is no part of any statement's cost
  auto n = [&](long v) { return Number::integer(ctx, v); };
  Number zero = n(0);
  Vector3 z = algebra::make_vector(zero, zero, n(1)), x = algebra::make_vector(n(1), zero, zero);
  Number quarter = Number::pi(ctx) / n(2);
  Quaternion p = algebra::axis_angle(z, quarter), q = algebra::axis_angle(x, quarter);
  Matrix3 mp = algebra::rotation_matrix(p), mq = algebra::rotation_matrix(q);
  Vector3 point = algebra::make_vector(n(1), n(2), n(3));
  Record out;
  auto field = [&](const char* name, Value v) { out.fields.push_back(Field{name, std::move(v)}); };
  auto counts = [&](const OpCounts& c) { return brief_counts(c, ctx); };
  if (task == "storage") {
    field("quaternion", n(static_cast<long>(p.components().size())));
    field("matrix", n(static_cast<long>(mp.size())));
    DualQuaternion d = DualQuaternion::rotation(p);
    Matrix4 h = algebra::homogeneous_matrix(d);
    field("dual", n(static_cast<long>(d.components().size())));
    field("matrix3x4", n(static_cast<long>(h.block<3, 4>(0, 0).size())));
    field("matrix4x4", n(static_cast<long>(h.size())));
  } else if (task == "compose") {
    field("quaternion", counts(measure([&] { (void)(p * q); })));
    field("matrix", counts(measure([&] { (void)algebra::multiply(mp, mq); })));
  } else if (task == "rotate") {
    field("sandwich", counts(measure([&] { (void)algebra::rotate(p, point); })));
    field("expanded", counts(measure([&] { (void)algebra::rotate_unit(p, point); })));
    field("matrix", counts(measure([&] { (void)algebra::multiply(mp, point); })));
    field("tomatrix", counts(measure([&] { (void)algebra::rotation_matrix(p); })));
  } else if (task == "invert") {
    field("conj", counts(measure([&] { (void)p.conj(); })));
    field("transpose", counts(measure([&] { (void)Matrix3(mp.transpose()); })));
    field("quaternion", counts(measure([&] { (void)p.inverse(); })));
    field("matrix", counts(measure([&] { (void)algebra::inverse(mp); })));
  } else if (task == "normalize") {
    Quaternion drifted = n(2) * p;
    Matrix3 m2 = mp * n(2);
    field("quaternion", counts(measure([&] { (void)drifted.normalized(); })));
    field("matrix", counts(measure([&] { (void)algebra::gram_schmidt(m2); })));
  } else if (task == "chain") {
    // a six-link arm: five products of its links, as dual quaternions and as 4×4 matrices
    std::array<DualQuaternion, 6> links;
    std::array<Matrix4, 6> frames;
    for (std::size_t i = 0; i < links.size(); ++i) {
      links[i] = algebra::dh(quarter, n(1), n(static_cast<long>(i)), quarter);
      frames[i] = algebra::homogeneous_matrix(links[i]);
    }
    field("dual", counts(measure([&] {
      DualQuaternion t = links[0];
      for (std::size_t i = 1; i < links.size(); ++i) t = t * links[i];
    })));
    field("matrix", counts(measure([&] {
      Matrix4 t = frames[0];
      for (std::size_t i = 1; i < frames.size(); ++i) t = algebra::multiply(t, frames[i]);
    })));
  } else {
    throw number::NumberError("compare: '" + task +
                              "' is not a task; the tasks are storage, compose, rotate, invert, normalize, chain");
  }
  return out;
}

const BuiltinRow k_teaching[] = {
    {"steps(expr: any)", "the value of expr, with its worked steps shown before it (as :steps on does)",
     "the derivation in the document's notation", "steps(i * j)", "(0, (0, 0, 1))", steps_fn, SpecialForm::steps},
    {"cost(expr: any)", "the real operations evaluating expr used: mul, add (and subtract), div, sqrt, trig",
     "counted where the algebra applies its formulas", "cost((1, 2, 3, 4) * (5, 6, 7, 8))",
     "(mul: 16, add: 12, div: 0, sqrt: 0, trig: 0)", cost_fn, SpecialForm::cost},
    {"compare(task: string)",
     "the lecture's advantages as measured counts, quaternion against matrix: \"storage\", \"compose\", \"rotate\", "
     "\"invert\", \"normalize\", \"chain\"",
     "the algebra's formulas run and counted", "compare(\"compose\")",
     "(quaternion: (mul: 16, add: 12), matrix: (mul: 27, add: 18))", compare_fn},
};

}  // namespace

Record counts_record(const algebra::OpCounts& c, Context& ctx) {
  auto n = [&](long v) { return Number::integer(ctx, v); };
  return Record{{Field{"mul", n(c.mul)}, Field{"add", n(c.add)}, Field{"div", n(c.div)}, Field{"sqrt", n(c.sqrt)},
                 Field{"trig", n(c.trig)}}};
}

std::span<const BuiltinRow> teaching_builtins() { return k_teaching; }

}  // namespace qc::lang
