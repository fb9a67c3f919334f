//! Numbers as formula nodes: how [`Display`] writes a number, a list, a matrix or a column into a
//! formula (an exact form as its fraction and roots, a decimal as a number node).

use crate::base::format::{number, Display};
use crate::steps::math::{self, Node};

impl Display {
    /// The number as a formula node: an exact form as its fraction and roots, a decimal as a
    /// number (m × 10^e in scientific notation).
    pub fn node(&self, x: f64) -> Node {
        thread_local! {
            /// A derivation shows the same numbers many times (a 7-matrix edit asks for ~590
            /// nodes, ~70 of them new): each node as it was made, by the number's bits and the
            /// display (the node depends on nothing else).
            static NODES: std::cell::RefCell<crate::base::BitsMap<(u64, u32, bool), Node>> =
                std::cell::RefCell::new(Default::default());
        }
        // An exact value computed in this request comes first, remembered by the number's bits
        // and the request ([`crate::base::surd::generation`]).
        if self.exact {
            thread_local! {
                static KNOWN_NODES: std::cell::RefCell<crate::base::BitsMap<(u64, u64), Node>> =
                    std::cell::RefCell::new(Default::default());
            }
            let key = (x.to_bits(), crate::base::surd::generation());
            if let Some(hit) = KNOWN_NODES.with(|c| c.borrow().get(&key).cloned()) {
                return hit;
            }
            if let Some(Some(e)) = crate::base::surd::known_form(x) {
                thread_local! {
                    /// The nodes of written forms, by their LaTeX: the next edit shows most of
                    /// the same forms again.
                    static FORMS: std::cell::RefCell<crate::base::BitsMap<String, Node>> =
                        std::cell::RefCell::new(Default::default());
                }
                let made = match FORMS.with(|c| c.borrow().get(&e.latex).cloned()) {
                    Some(hit) => hit,
                    None => {
                        let made = math::parse(&e.latex).unwrap_or_else(|_| Node::number(&e.text));
                        FORMS.with(|c| {
                            crate::base::remember(&mut c.borrow_mut(), e.latex, made.clone())
                        });
                        made
                    }
                };
                KNOWN_NODES.with(|c| crate::base::remember(&mut c.borrow_mut(), key, made.clone()));
                return made;
            }
        }
        let key = (x.to_bits(), self.precision, self.exact);
        if let Some(hit) = NODES.with(|c| c.borrow().get(&key).cloned()) {
            return hit;
        }
        let made = match self.exact_form(x) {
            Some(e) => math::parse(&e.latex).unwrap_or_else(|_| Node::number(&e.text)),
            None => Node::number(&number(x, self.precision)),
        };
        NODES.with(|c| crate::base::remember(&mut c.borrow_mut(), key, made.clone()));
        made
    }

    /// Numbers with `separator` (LaTeX of the core's) between them.
    pub fn list(&self, xs: &[f64], separator: &'static str) -> Node {
        Node::join(xs.iter().map(|&x| self.node(x)), separator)
    }

    /// A matrix of numbers, row by row.
    pub fn grid<'a>(&self, rows: impl Iterator<Item = &'a [f64]>) -> Node {
        Node::matrix(
            rows.map(|r| r.iter().map(|&x| self.node(x)).collect())
                .collect(),
        )
    }

    /// A column vector.
    pub fn column(&self, values: &[f64]) -> Node {
        Node::matrix(values.iter().map(|&x| vec![self.node(x)]).collect())
    }
}
