//! `#[variables]`: the one declaration of a unit's variables.
//!
//! Applied to an inline module of `const NAME: Var = …;` items, it gives each variable its
//! value reference from the declaration order (the first at 0, each next one right after the
//! previous variable's last scalar, or at `#[vr(N)]` where a block starts; N may be a constant
//! expression), takes its
//! description from its doc comment, and adds `pub const VARIABLES: &[Var]`, the list in
//! declaration order. So a variable's name, type, unit, causality, dimensions and description
//! are written once, and its value reference is derived, as the Reference-FMUs derive theirs
//! from an enum.

use proc_macro::TokenStream;
use quote::quote;
use syn::{Attribute, Expr, Item, ItemConst, ItemMod, parse_macro_input, spanned::Spanned};

#[proc_macro_attribute]
pub fn variables(attr: TokenStream, item: TokenStream) -> TokenStream {
    if !attr.is_empty() {
        return syn::Error::new(
            proc_macro2::Span::call_site(),
            "#[variables] takes no arguments",
        )
        .to_compile_error()
        .into();
    }
    let mut module = parse_macro_input!(item as ItemMod);
    match declare(&mut module) {
        Ok(()) => quote!(#module).into(),
        Err(e) => e.to_compile_error().into(),
    }
}

fn declare(module: &mut ItemMod) -> syn::Result<()> {
    let Some((_, items)) = module.content.as_mut() else {
        return Err(syn::Error::new(
            module.span(),
            "#[variables] needs an inline module: `mod vars { … }`",
        ));
    };
    let mut previous: Option<syn::Ident> = None;
    let mut names = Vec::new();
    let mut ordered: Vec<Item> = Vec::new();
    for item in items.iter_mut() {
        let Item::Const(c) = item else { continue };
        if !is_var(c) {
            continue;
        }
        let vr = take_vr(&mut c.attrs)?;
        let description = doc_text(&c.attrs).ok_or_else(|| {
            syn::Error::new(
                c.ident.span(),
                format!(
                    "variable `{}` needs a doc comment: it is its description",
                    c.ident
                ),
            )
        })?;
        if let (Some(n), Some(p)) = (&vr, &previous) {
            let message = format!(
                "`{}` at #[vr] before the end of `{p}`: declare in value-reference order",
                c.ident
            );
            ordered.push(syn::parse_quote! {
                const _: () = assert!(#n >= #p.next_vr(), #message);
            });
        }
        let at = match (vr, &previous) {
            (Some(n), _) => quote!(#n),
            (None, Some(p)) => quote!(#p.next_vr()),
            (None, None) => quote!(0),
        };
        let expr = &c.expr;
        let declared: Expr = syn::parse_quote!((#expr).at(#at).describe(#description));
        *c.expr = declared;
        previous = Some(c.ident.clone());
        names.push(c.ident.clone());
    }
    items.extend(ordered);
    items.push(syn::parse_quote! {
        /// Every variable of this module in declaration order (value-reference order).
        pub const VARIABLES: &[::fmu_export::declare::Var] = &[#(#names),*];
    });
    Ok(())
}

/// A `const` whose type is `Var` (written `Var` or as a path ending in it).
fn is_var(c: &ItemConst) -> bool {
    matches!(&*c.ty, syn::Type::Path(p) if p.path.segments.last().is_some_and(|s| s.ident == "Var"))
}

/// Remove `#[vr(N)]` and return N: a literal, or a constant expression such as the value
/// reference of a layout shared with another unit (`#[vr(preview::POSITION.vr)]`).
fn take_vr(attrs: &mut Vec<Attribute>) -> syn::Result<Option<Expr>> {
    let mut found = None;
    let mut error = None;
    attrs.retain(|a| {
        if !a.path().is_ident("vr") {
            return true;
        }
        match a.parse_args::<Expr>() {
            Ok(n) => found = Some(n),
            Err(e) => error = Some(e),
        }
        false
    });
    match error {
        Some(e) => Err(e),
        None => Ok(found),
    }
}

/// The doc comment as one line: lines trimmed and joined by spaces, blank lines as breaks.
fn doc_text(attrs: &[Attribute]) -> Option<String> {
    let lines: Vec<String> = attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .collect();
    let text = lines
        .split(|l| l.is_empty())
        .map(|paragraph| paragraph.join(" "))
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join(" ");
    (!text.is_empty()).then_some(text)
}
