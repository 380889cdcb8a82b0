// A small reader of the DOT subset the diagram writer uses, written from the
// DOT grammar (graphviz.org/doc/info/lang.html), for tests: statements
// `ID [attrs]`, `ID -> ID [attrs]`, `graph|node|edge [attrs]` and nested
// `subgraph ID { ... }`. Unterminated strings, unbalanced braces or tokens out
// of place fail the parse (ok = false), so a broken file cannot pass.
#pragma once

#include <cctype>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hydronet::test {

struct DotNode {
  std::string id;
  std::map<std::string, std::string> attrs;  // values as Graphviz shows them (see show_label)
  std::vector<std::string> clusters;         // enclosing subgraphs, outermost first
};

struct DotEdge {
  std::string tail, head;
  std::map<std::string, std::string> attrs;
};

struct DotGraph {
  bool ok = false;
  std::string error;
  std::map<std::string, std::string> graph_attrs;
  std::map<std::string, DotNode> nodes;  // by id
  std::vector<DotEdge> edges;
  std::map<std::string, std::map<std::string, std::string>> clusters;  // subgraph id -> its graph attrs
};

namespace dot_detail {

struct Token {
  enum Kind { Id, Quoted, Symbol, End } kind;
  std::string text;  // Quoted: the content with only \" unescaped (the DOT lexer's rule)
};

inline bool tokenize(const std::string& s, std::vector<Token>& out, std::string& error) {
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '"') {
      std::string t;
      ++i;
      bool closed = false;
      while (i < s.size()) {
        if (s[i] == '\\' && i + 1 < s.size()) {
          if (s[i + 1] == '"') {
            t += '"';
          } else {
            t += s[i];
            t += s[i + 1];
          }
          i += 2;
        } else if (s[i] == '"') {
          closed = true;
          ++i;
          break;
        } else if (s[i] == '\n') {
          error = "raw newline in a string";
          return false;
        } else {
          t += s[i++];
        }
      }
      if (!closed) {
        error = "unterminated string";
        return false;
      }
      out.push_back({Token::Quoted, t});
    } else if (c == '-' && i + 1 < s.size() && s[i + 1] == '>') {
      out.push_back({Token::Symbol, "->"});
      i += 2;
    } else if (std::string("{}[]=;,").find(c) != std::string::npos) {
      out.push_back({Token::Symbol, std::string(1, c)});
      ++i;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') {
      std::string t;
      while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_' || s[i] == '.'))
        t += s[i++];
      out.push_back({Token::Id, t});
    } else {
      error = std::string("unexpected character '") + c + "'";
      return false;
    }
  }
  out.push_back({Token::End, ""});
  return true;
}

class Parser {
 public:
  Parser(std::vector<Token> t, DotGraph& g) : t_(std::move(t)), g_(g) {}
  bool graph() {
    if (!keyword("digraph")) return fail("expected digraph");
    if (!id()) return fail("expected the graph's id");
    if (!symbol("{")) return fail("expected {");
    std::vector<std::string> clusters;
    if (!statements(clusters, g_.graph_attrs)) return false;
    if (!symbol("}")) return fail("expected } at the end");
    if (t_[p_].kind != Token::End) return fail("text after the graph");
    return true;
  }

 private:
  bool fail(const std::string& why) {
    if (g_.error.empty()) g_.error = why + " at token " + std::to_string(p_) + " '" + t_[p_].text + "'";
    return false;
  }
  bool symbol(const char* s) {
    if (t_[p_].kind == Token::Symbol && t_[p_].text == s) return ++p_, true;
    return false;
  }
  bool keyword(const char* s) {
    if (t_[p_].kind == Token::Id && t_[p_].text == s) return ++p_, true;
    return false;
  }
  bool id(std::string* out = nullptr) {
    if (t_[p_].kind != Token::Id && t_[p_].kind != Token::Quoted) return false;
    if (out) *out = t_[p_].text;
    ++p_;
    return true;
  }
  bool attrs(std::map<std::string, std::string>& a) {
    if (!symbol("[")) return true;
    while (!symbol("]")) {
      std::string k, v;
      if (!id(&k) || !symbol("=") || !id(&v)) return fail("bad attribute");
      a[k] = v;
      (void)(symbol(",") || symbol(";"));
    }
    return true;
  }
  bool statements(std::vector<std::string>& clusters, std::map<std::string, std::string>& graph_attrs) {
    while (!(t_[p_].kind == Token::Symbol && t_[p_].text == "}")) {
      if (t_[p_].kind == Token::End) return fail("unbalanced {");
      if (keyword("graph")) {
        if (!attrs(graph_attrs)) return false;
      } else if (keyword("node") || keyword("edge")) {
        std::map<std::string, std::string> ignored;
        if (!attrs(ignored)) return false;
      } else if (keyword("subgraph")) {
        std::string name;
        if (!id(&name) || !symbol("{")) return fail("bad subgraph");
        if (g_.clusters.count(name)) return fail("subgraph " + name + " twice");
        clusters.push_back(name);
        if (!statements(clusters, g_.clusters[name]) || !symbol("}")) return fail("bad subgraph body");
        clusters.pop_back();
      } else {
        std::string a;
        if (!id(&a)) return fail("expected a statement");
        if (symbol("->")) {
          DotEdge e;
          e.tail = a;
          if (!id(&e.head) || !attrs(e.attrs)) return fail("bad edge");
          // An edge declares its end points where they are not declared yet.
          for (const auto& n : {e.tail, e.head})
            if (!g_.nodes.count(n)) g_.nodes[n] = DotNode{n, {}, clusters};
          g_.edges.push_back(e);
        } else {
          if (g_.nodes.count(a)) return fail("node " + a + " declared twice");
          DotNode n{a, {}, clusters};
          if (!attrs(n.attrs)) return false;
          g_.nodes[a] = n;
        }
      }
      (void)symbol(";");
    }
    return true;
  }
  std::vector<Token> t_;
  DotGraph& g_;
  std::size_t p_ = 0;
};

}  // namespace dot_detail

inline DotGraph parse_dot(const std::string& text) {
  DotGraph g;
  std::vector<dot_detail::Token> tokens;
  if (!dot_detail::tokenize(text, tokens, g.error)) return g;
  dot_detail::Parser p(std::move(tokens), g);
  g.ok = p.graph();
  return g;
}

// A label as Graphviz draws it: \" -> ", \\ -> \, \n -> newline, &amp; -> &.
inline std::string show_label(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char n = s[++i];
      out += n == 'n' ? '\n' : n;
    } else if (s.compare(i, 5, "&amp;") == 0) {
      out += '&';
      i += 4;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace hydronet::test
